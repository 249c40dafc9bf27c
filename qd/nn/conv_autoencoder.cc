#include "qd/nn/conv_autoencoder.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace ruda {
namespace {

constexpr std::size_t kEncodeChunk = 64;  // samples per parallel chunk when encoding

// Fisher-Yates with the run's generator
void shuffle(std::vector<Eigen::Index>& v, Rng& rng) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng.below(i)]);
}

}  // namespace

ConvAutoEncoder::ConvAutoEncoder(AutoEncoderConfig config, Rng& rng)
    : config_(config),
      encoder_layers_(0),
      net_(nn::make_autoencoder<float>(config.shape, &encoder_layers_)),
      threads_(config.threads > 0 ? config.threads : omp_get_max_threads()) {
  if (config.batch_size < 1 || config.lanes < 1 || config.max_epochs < 1 || config.patience < 1) {
    throw std::invalid_argument("auto-encoder batch size, lanes, epochs and patience must be >= 1");
  }
  // Eigen's own threads would make the summation order depend on the thread count
  Eigen::setNbThreads(1);
  params_.resize(static_cast<Eigen::Index>(net_.parameter_count()));
  net_.initialise(params_.data(), rng);
  adam_m_ = Eigen::VectorXf::Zero(params_.size());
  adam_v_ = Eigen::VectorXf::Zero(params_.size());
  lane_grads_.assign(config.lanes, Eigen::VectorXf::Zero(params_.size()));
}

void ConvAutoEncoder::set_state(State s) {
  const auto n = params_.size();
  if (s.params.size() != n || s.adam_m.size() != n || s.adam_v.size() != n ||
      (s.scaling.fitted() && s.scaling.mean.size() != input_dimension())) {
    throw std::invalid_argument("auto-encoder state does not match the network's shape");
  }
  params_ = std::move(s.params);
  adam_m_ = std::move(s.adam_m);
  adam_v_ = std::move(s.adam_v);
  adam_t_ = s.adam_t;
  scaling_ = std::move(s.scaling);
}

ConvAutoEncoder::Mat ConvAutoEncoder::columns(const RowMatrix& scaled,
                                              const std::vector<Eigen::Index>& rows,
                                              std::size_t begin, std::size_t end) const {
  Mat x(scaled.cols(), static_cast<Eigen::Index>(end - begin));
  for (std::size_t i = begin; i < end; ++i) {
    x.col(static_cast<Eigen::Index>(i - begin)) = scaled.row(rows[i]).transpose().cast<float>();
  }
  return x;
}

double ConvAutoEncoder::step(const RowMatrix& scaled, const std::vector<Eigen::Index>& order,
                             std::size_t begin, std::size_t end) {
  const std::size_t n = end - begin;
  const int lanes = config_.lanes;
  const float grad_scale = 2.0f / static_cast<float>(n * input_dimension());
  std::vector<double> lane_sse(lanes, 0.0);

  // gradients of fixed slices, in parallel
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (int lane = 0; lane < lanes; ++lane) {
    const std::size_t lo = begin + n * lane / lanes, hi = begin + n * (lane + 1) / lanes;
    lane_grads_[lane].setZero();
    if (lo == hi) continue;
    nn::Workspace<float> ws;
    Mat x = columns(scaled, order, lo, hi);
    net_.forward(params_.data(), x, ws);
    Mat diff = ws.acts.back() - x;
    lane_sse[lane] = diff.cast<double>().squaredNorm();
    net_.backward(params_.data(), diff * grad_scale, ws, lane_grads_[lane].data());
  }

  // summed in lane order; then Adam
  for (int lane = 1; lane < lanes; ++lane) lane_grads_[0] += lane_grads_[lane];
  const Eigen::VectorXf& g = lane_grads_[0];
  ++adam_t_;
  const float b1 = static_cast<float>(config_.beta1), b2 = static_cast<float>(config_.beta2);
  adam_m_ = b1 * adam_m_ + (1 - b1) * g;
  adam_v_ = b2 * adam_v_ + (1 - b2) * g.cwiseProduct(g);
  const double c1 = 1 - std::pow(config_.beta1, static_cast<double>(adam_t_));
  const double c2 = 1 - std::pow(config_.beta2, static_cast<double>(adam_t_));
  const float lr = static_cast<float>(config_.learning_rate * std::sqrt(c2) / c1);
  const float eps = static_cast<float>(config_.adam_epsilon * std::sqrt(c2));
  params_.array() -= lr * adam_m_.array() / (adam_v_.array().sqrt() + eps);

  double sse = 0;
  for (double s : lane_sse) sse += s;
  return sse;
}

double ConvAutoEncoder::loss(const RowMatrix& scaled, const std::vector<Eigen::Index>& rows) const {
  const std::size_t chunks = (rows.size() + kEncodeChunk - 1) / kEncodeChunk;
  std::vector<double> sse(chunks, 0.0);
#pragma omp parallel for num_threads(threads_) schedule(dynamic, 1)
  for (std::size_t c = 0; c < chunks; ++c) {
    const std::size_t lo = c * kEncodeChunk, hi = std::min(rows.size(), lo + kEncodeChunk);
    nn::Workspace<float> ws;
    Mat x = columns(scaled, rows, lo, hi);
    net_.forward(params_.data(), x, ws);
    sse[c] = (ws.acts.back() - x).cast<double>().squaredNorm();
  }
  double total = 0;
  for (double s : sse) total += s;
  return total / (static_cast<double>(rows.size()) * input_dimension());
}

TrainingReport ConvAutoEncoder::train(const RowMatrix& observations, Rng& rng) {
  auto t0 = std::chrono::steady_clock::now();
  if (observations.cols() != input_dimension()) {
    throw std::invalid_argument("observation of the wrong size for the auto-encoder");
  }
  if (observations.rows() < 2) throw std::invalid_argument("training needs two observations");
  scaling_.fit(observations);
  const RowMatrix scaled = scaling_.apply(observations);
  const auto n = static_cast<std::size_t>(observations.rows());
  const bool split = static_cast<int>(n) > config_.split_above;

  TrainingReport report;
  report.rows = static_cast<int>(n);
  double best = std::numeric_limits<double>::infinity();
  Eigen::VectorXf best_params = params_;
  int stale = 0;
  std::vector<Eigen::Index> all(n);
  std::iota(all.begin(), all.end(), 0);
  for (int epoch = 0; epoch < config_.max_epochs && stale < config_.patience; ++epoch) {
    // this epoch's split and order
    std::vector<Eigen::Index> order = all, validation = all;
    if (split) {
      shuffle(order, rng);
      const auto n_val = static_cast<std::size_t>(std::round(config_.validation_share * n));
      validation.assign(order.begin(), order.begin() + n_val);
      order.erase(order.begin(), order.begin() + n_val);
    }
    shuffle(order, rng);

    double sse = 0;
    for (std::size_t b = 0; b < order.size(); b += config_.batch_size) {
      sse += step(scaled, order, b, std::min(order.size(), b + config_.batch_size));
    }
    const double train_loss = sse / (static_cast<double>(order.size()) * input_dimension());
    const double val_loss = loss(scaled, validation);
    ++report.epochs;
    if (val_loss < best) {
      best = val_loss;
      best_params = params_;
      report.train_loss = train_loss;
      report.validation_loss = val_loss;
      stale = 0;
    } else {
      ++stale;
    }
  }
  params_ = best_params;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

RowMatrix ConvAutoEncoder::encode(const RowMatrix& observations) const {
  if (!scaling_.fitted()) throw std::logic_error("auto-encoder used before training");
  const RowMatrix scaled = scaling_.apply(observations);
  const auto n = static_cast<std::size_t>(observations.rows());
  std::vector<Eigen::Index> rows(n);
  std::iota(rows.begin(), rows.end(), 0);
  RowMatrix out(observations.rows(), latent_dimension());
  const std::size_t chunks = (n + kEncodeChunk - 1) / kEncodeChunk;
#pragma omp parallel for num_threads(threads_) schedule(dynamic, 1)
  for (std::size_t c = 0; c < chunks; ++c) {
    const std::size_t lo = c * kEncodeChunk, hi = std::min(n, lo + kEncodeChunk);
    nn::Workspace<float> ws;
    net_.forward(params_.data(), columns(scaled, rows, lo, hi), ws, 0, encoder_layers_);
    out.middleRows(static_cast<Eigen::Index>(lo), static_cast<Eigen::Index>(hi - lo)) =
        ws.acts[encoder_layers_].transpose().cast<double>();
  }
  return out;
}

double ConvAutoEncoder::reconstruction_loss(const RowMatrix& observations) const {
  if (!scaling_.fitted()) throw std::logic_error("auto-encoder used before training");
  std::vector<Eigen::Index> rows(static_cast<std::size_t>(observations.rows()));
  std::iota(rows.begin(), rows.end(), 0);
  return loss(scaling_.apply(observations), rows);
}

}  // namespace ruda
