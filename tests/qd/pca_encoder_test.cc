#include "qd/pca_encoder.h"

#include <gtest/gtest.h>

#include <Eigen/QR>

namespace ruda {
namespace {

TEST(PcaEncoderTest, RecoversAPlantedSubspace) {
  Rng rng(1);
  const int n = 300, dim = 20, k = 3;
  Eigen::MatrixXd basis(k, dim);
  for (Eigen::Index i = 0; i < basis.size(); ++i) basis.data()[i] = rng.uniform(-1, 1);
  RowMatrix x(n, dim);
  for (int i = 0; i < n; ++i) {
    Eigen::RowVectorXd z(k);
    for (int j = 0; j < k; ++j) z[j] = rng.uniform(-3, 3);
    x.row(i) = z * basis;
    for (int j = 0; j < dim; ++j) x(i, j) += 1e-4 * rng.uniform(-1, 1) + 5.0;  // offset too
  }
  PcaEncoder pca(dim, {k, false});
  TrainingReport r = pca.train(x, rng);
  EXPECT_LT(r.train_loss, 1e-7);
  // the projector onto the found components equals the projector onto the planted rows
  Eigen::MatrixXd q =
      basis.transpose().householderQr().householderQ() * Eigen::MatrixXd::Identity(dim, k);
  Eigen::MatrixXd planted = q * q.transpose();
  Eigen::MatrixXd found = pca.components() * pca.components().transpose();
  EXPECT_LT((planted - found).norm(), 1e-3);
  EXPECT_EQ(pca.encode(x).cols(), k);
}

TEST(PcaEncoderTest, EncodingBeforeTrainingIsAnError) {
  PcaEncoder pca(4, {2, true});
  EXPECT_THROW(pca.encode(RowMatrix::Zero(1, 4)), std::logic_error);
}

}  // namespace
}  // namespace ruda
