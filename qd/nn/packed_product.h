// Matrix products computed exactly as Eigen computes them, without its per-call overheads.
//
// Eigen's product c.noalias() = a * b (or += a * b) on large enough matrices runs its blocked
// GEMM: it allocates packing buffers (on the heap beyond 128 KB, so that a training step faulted
// fresh pages in at every product), packs both operands into its kernel's layout, and runs the
// kernel block by block. The code below runs the loops of that GEMM
// (general_matrix_matrix_product<..., ColMajor>::run, Eigen 3.4, single-threaded) with the
// same blocking sizes, packing routines and kernel, so c is bit-identical to Eigen's product:
//   - GemmBuffers keeps the packing buffers from one product to the next;
//   - PackedLhs packs a once for many products a b (the lanes of a mini-batch each multiply the
//     same weights, 256 x 3328 for the first Linear layer, by their own 16 columns: packing the
//     weights cost each lane about as much as its product).
// Where Eigen would take another path (matrices small enough for its coefficient-wise product,
// a single row or column, other blocking sizes), they decline and the caller uses Eigen.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <vector>

namespace ruda::nn {

template <typename S>
using Mat = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
template <typename S>
using AlignedVector = std::vector<S, Eigen::aligned_allocator<S>>;

namespace detail {

// the types Eigen's product instantiates for a column-major destination; LhsOrder and RhsOrder
// are the operands' storage orders (RowMajor: the transpose of a column-major matrix)
template <typename S, int LhsOrder, int RhsOrder>
struct EigenGemm {
  using Index = Eigen::Index;
  using Traits = Eigen::internal::gebp_traits<S, S>;
  using LhsMapper = Eigen::internal::const_blas_data_mapper<S, Index, LhsOrder>;
  using RhsMapper = Eigen::internal::const_blas_data_mapper<S, Index, RhsOrder>;
  using ResMapper =
      Eigen::internal::blas_data_mapper<S, Index, Eigen::ColMajor, Eigen::Unaligned, 1>;
  using PackLhs =
      Eigen::internal::gemm_pack_lhs<S, Index, LhsMapper, Traits::mr, Traits::LhsProgress,
                                     typename Traits::LhsPacket4Packing, LhsOrder>;
  using PackRhs = Eigen::internal::gemm_pack_rhs<S, Index, RhsMapper, Traits::nr, RhsOrder>;
  using Kernel = Eigen::internal::gebp_kernel<S, S, Index, ResMapper, Traits::mr, Traits::nr>;
  using Blocking = Eigen::internal::gemm_blocking_space<Eigen::ColMajor, S, S, Eigen::Dynamic,
                                                        Eigen::Dynamic, Eigen::Dynamic>;
};

// whether Eigen computes a (rows x depth) times (depth x cols) product with its blocked GEMM:
// not with its coefficient-wise code for small matrices, nor as a matrix-vector product
inline bool eigen_uses_gemm(Eigen::Index rows, Eigen::Index cols, Eigen::Index depth) {
  return depth + rows + cols >= EIGEN_GEMM_TO_COEFFBASED_THRESHOLD && rows > 1 && cols > 1 &&
         depth > 0;
}

// Eigen's setZero of the destination before c = a b
template <typename S>
void zero(S* c, Eigen::Index ldc, Eigen::Index rows, Eigen::Index cols) {
  for (Eigen::Index j = 0; j < cols; ++j) std::fill(c + j * ldc, c + j * ldc + rows, S(0));
}

template <typename S>
void grow(AlignedVector<S>& v, Eigen::Index size) {
  if (static_cast<Eigen::Index>(v.size()) < size) v.resize(static_cast<std::size_t>(size));
}

}  // namespace detail

// the packing buffers of Eigen's GEMM, kept between products
template <typename S>
class GemmBuffers {
 public:
  using Index = Eigen::Index;

  // c (rows x cols, column-major, leading dimension ldc) = a b, or += a b when add; a
  // (rows x depth) and b (depth x cols) stored in LhsOrder and RhsOrder with leading dimensions
  // lda and ldb. Returns false, with c untouched, where Eigen would not run its GEMM
  template <int LhsOrder, int RhsOrder>
  bool multiply(const S* a, Index lda, const S* b, Index ldb, S* c, Index ldc, Index rows,
                Index cols, Index depth, bool add) {
    using G = detail::EigenGemm<S, LhsOrder, RhsOrder>;
    if (!detail::eigen_uses_gemm(rows, cols, depth)) return false;
    if (!add) detail::zero(c, ldc, rows, cols);
    const typename G::Blocking blocking(rows, cols, depth, 1, true);
    const Index kc = blocking.kc(), mc = std::min(rows, blocking.mc());
    const Index nc = std::min(cols, blocking.nc());
    detail::grow(block_a, kc * mc);
    detail::grow(block_b, kc * nc);
    const typename G::LhsMapper lhs(a, lda);
    const typename G::RhsMapper rhs(b, ldb);
    const typename G::ResMapper res(c, ldc, 1);
    typename G::PackLhs pack_lhs;
    typename G::PackRhs pack_rhs;
    typename G::Kernel gebp;
    const bool pack_rhs_once = mc != rows && kc == depth && nc == cols;
    for (Index i2 = 0; i2 < rows; i2 += mc) {
      const Index actual_mc = std::min(mc, rows - i2);
      for (Index k2 = 0; k2 < depth; k2 += kc) {
        const Index actual_kc = std::min(kc, depth - k2);
        pack_lhs(block_a.data(), lhs.getSubMapper(i2, k2), actual_kc, actual_mc);
        for (Index j2 = 0; j2 < cols; j2 += nc) {
          const Index actual_nc = std::min(nc, cols - j2);
          if (!pack_rhs_once || i2 == 0) {
            pack_rhs(block_b.data(), rhs.getSubMapper(k2, j2), actual_kc, actual_nc);
          }
          gebp(res.getSubMapper(i2, j2), block_a.data(), block_b.data(), actual_mc, actual_kc,
               actual_nc, S(1));
        }
      }
    }
    return true;
  }

  AlignedVector<S> block_a, block_b;
};

// dst = lhs * rhs, or += when add, as Eigen computes it, through buffers when given. lhs and
// rhs: column-major matrices or maps, or their transposes; dst sized by the caller
template <typename S, typename Lhs, typename Rhs, typename Dst>
void product(GemmBuffers<S>* buffers, const Lhs& lhs, const Rhs& rhs, Dst&& dst, bool add) {
  constexpr int lhs_order = (Lhs::Flags & Eigen::RowMajorBit) ? Eigen::RowMajor : Eigen::ColMajor;
  constexpr int rhs_order = (Rhs::Flags & Eigen::RowMajorBit) ? Eigen::RowMajor : Eigen::ColMajor;
  if (buffers && buffers->template multiply<lhs_order, rhs_order>(
                     lhs.data(), lhs.outerStride(), rhs.data(), rhs.outerStride(), dst.data(),
                     dst.outerStride(), lhs.rows(), rhs.cols(), lhs.cols(), add)) {
    return;
  }
  if (add) {
    dst.noalias() += lhs * rhs;
  } else {
    dst.noalias() = lhs * rhs;
  }
}

// a packed once for products a b with many b. LhsOrder: Eigen::ColMajor, a(i, p) =
// a[i + p stride] (a weight matrix), or Eigen::RowMajor, a(i, p) = a[i stride + p] (the
// transpose of a column-major weight matrix)
template <typename S, int LhsOrder>
class PackedLhs {
 public:
  using Index = Eigen::Index;

  // packs a (rows x depth) for products with cols columns
  void pack(const S* a, Index rows, Index depth, Index stride, Index cols) {
    rows_ = rows;
    depth_ = depth;
    const typename G::Blocking blocking(rows, cols, depth, 1, true);
    kc_ = blocking.kc();
    mc_ = std::min(rows, blocking.mc());
    block_offsets_.clear();
    Index size = 0;
    for (Index i2 = 0; i2 < rows; i2 += mc_) {
      for (Index k2 = 0; k2 < depth; k2 += kc_) {
        block_offsets_.push_back(size);
        // 16 scalars: every block starts aligned for the kernel's aligned loads
        size += (std::min(mc_, rows - i2) * std::min(kc_, depth - k2) + 15) / 16 * 16;
      }
    }
    packed_.resize(static_cast<std::size_t>(size));
    const typename G::LhsMapper lhs(a, stride);
    typename G::PackLhs pack_lhs;
    std::size_t block = 0;
    for (Index i2 = 0; i2 < rows; i2 += mc_) {
      for (Index k2 = 0; k2 < depth; k2 += kc_) {
        pack_lhs(packed_.data() + block_offsets_[block++], lhs.getSubMapper(i2, k2),
                 std::min(kc_, depth - k2), std::min(mc_, rows - i2));
      }
    }
  }

  // c (rows x n, column-major, leading dimension ldc) = a b, b (depth x n, column-major,
  // leading dimension ldb), packing b in buffers. Returns false, with c untouched, where
  // Eigen's product would not run this code with this packing
  bool multiply(const S* b, Index ldb, Index n, S* c, Index ldc, GemmBuffers<S>& buffers) const {
    if (packed_.empty() || !detail::eigen_uses_gemm(rows_, n, depth_)) return false;
    const typename G::Blocking blocking(rows_, n, depth_, 1, true);
    if (blocking.kc() != kc_ || std::min(rows_, blocking.mc()) != mc_) return false;
    const Index nc = std::min(n, blocking.nc());
    detail::zero(c, ldc, rows_, n);
    detail::grow(buffers.block_b, kc_ * nc);
    const typename G::RhsMapper rhs(b, ldb);
    const typename G::ResMapper res(c, ldc, 1);
    typename G::PackRhs pack_rhs;
    typename G::Kernel gebp;
    const bool pack_rhs_once = mc_ != rows_ && kc_ == depth_ && nc == n;
    std::size_t block = 0;
    for (Index i2 = 0; i2 < rows_; i2 += mc_) {
      const Index actual_mc = std::min(mc_, rows_ - i2);
      for (Index k2 = 0; k2 < depth_; k2 += kc_) {
        const Index actual_kc = std::min(kc_, depth_ - k2);
        const S* block_a = packed_.data() + block_offsets_[block++];
        for (Index j2 = 0; j2 < n; j2 += nc) {
          const Index actual_nc = std::min(nc, n - j2);
          if (!pack_rhs_once || i2 == 0) {
            pack_rhs(buffers.block_b.data(), rhs.getSubMapper(k2, j2), actual_kc, actual_nc);
          }
          gebp(res.getSubMapper(i2, j2), block_a, buffers.block_b.data(), actual_mc, actual_kc,
               actual_nc, S(1));
        }
      }
    }
    return true;
  }

 private:
  using G = detail::EigenGemm<S, LhsOrder, Eigen::ColMajor>;

  Index rows_ = 0, depth_ = 0, kc_ = 0, mc_ = 0;
  std::vector<Index> block_offsets_;
  AlignedVector<S> packed_;
};

// a layer's weights packed for the lanes of one step: for y = W x and for dx = W^T dy,
template <typename S>
struct PackedWeights {
  PackedLhs<S, Eigen::ColMajor> forward;
  PackedLhs<S, Eigen::RowMajor> backward;
  Mat<S> transformed;  // or the weights in another basis (winograd.h's U)
};

}  // namespace ruda::nn
