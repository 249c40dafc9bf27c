// Correlations of kernel size 3 as Winograd's minimal filtering F(4, 3) (Lavin and Gray, "Fast
// algorithms for convolutional neural networks", CVPR 2016), over channels.
//
// Four outputs of a channel pair take 12 multiplications directly; F(4, 3) computes them from
// six transformed inputs and six transformed weights, six multiplications. Over channels a tile
// of four outputs is then six products, U_xi V_xi for xi = 0..5: U_xi (c_out x c_in) the
// weights transformed, V_xi (c_in x tiles) the inputs transformed: 6 T c_out c_in multiply-adds
// against 3 l_y c_out c_in for a direct correlation (0.54 for the paper's 26 outputs, 7 tiles;
// against a ConvTranspose1d's direct product, which skips the padding, 0.54-0.58).
//
// The same function in exact arithmetic, not in floating point: the sums are taken in another
// order and the weights are scaled by 1/4, 1/6, 1/12 and 1/24, so the results round
// differently from the direct correlation (tests bound it; CHANGELOG.md measures what it
// changes in a run). The gradients are those of this computation, the transposed transforms.
//
// The correlation: y(o, s) = sum_i sum_j K(o, i, j) x(i, s + j - pad) for s < l_y, with x zero
// outside [0, l_x): a Conv1d is one with pad 0, a ConvTranspose1d one with pad 2 and its kernel
// flipped. Batches are channel-major per sample (nn_layers.h); the transforms work on a
// time-major copy of one sample at a time (a column per time step, contiguous over channels),
// so every transform is a sum of whole channel vectors. Every sum has a fixed order: results
// depend on nothing but the inputs.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>

#include "qd/nn/packed_product.h"
#include "qd/nn/transpose.h"

namespace ruda::nn::winograd {

using Eigen::Index;

constexpr Index kOutputs = 4, kPoints = 6, kTaps = 3;

// where K(o, i, j) lies in a layer's parameters: p[offset + o o_stride + i i_stride + j j_stride]
struct KernelLayout {
  Index o_stride, i_stride, j_stride, offset;
};

struct Correlation {
  Index c_in, c_out, l_x, l_y, pad;
  KernelLayout kernel;
  Index tiles() const { return (l_y + kOutputs - 1) / kOutputs; }
  // input steps the tiles read, from step -pad on
  Index span() const { return kOutputs * tiles() + kTaps - 1; }
  double multiply_adds() const {
    return static_cast<double>(kPoints) * static_cast<double>(tiles() * c_out * c_in);
  }
};

// the transforms, with the points 0, 1, -1, 2, -2 and infinity: v = Bt d (6 inputs), u = G k
// (3 weights), y = At m (6 products to 4 outputs), with
//   Bt = | 4  0 -5  0  1  0 |   G = | 1/4     0    0 |   At = | 1  1  1  1  1  0 |
//        | 0 -4 -4  1  1  0 |       | -1/6 -1/6 -1/6 |        | 0  1 -1  2 -2  0 |
//        | 0  4 -4 -1  1  0 |       | -1/6  1/6 -1/6 |        | 0  1  1  4  4  0 |
//        | 0 -2 -1  2  1  0 |       | 1/24 1/12  1/6 |        | 0  1 -1  8 -8  1 |
//        | 0  2 -1 -2  1  0 |       | 1/24 -1/12 1/6 |
//        | 0  4  0 -5  0  1 |       | 0       0    1 |
// The gradients go through their transposes: dM = A dY, dD = B dV, dK = G^T dU. The weights'
// transforms run once a step and are written as the table G; the inputs' and outputs', in every
// pass, as the sums below, with shared partial sums.
template <typename S>
inline constexpr std::array<std::array<S, 3>, 6> kG{{{S(1) / 4, 0, 0},
                                                     {S(-1) / 6, S(-1) / 6, S(-1) / 6},
                                                     {S(-1) / 6, S(1) / 6, S(-1) / 6},
                                                     {S(1) / 24, S(1) / 12, S(1) / 6},
                                                     {S(1) / 24, S(-1) / 12, S(1) / 6},
                                                     {0, 0, 1}}};

namespace detail {

// gcc warns that a template argument of vector type (Eigen's packets) drops its alignment
// attribute; Eigen silences the same warning in its own headers
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wignored-attributes"

// f.operator()<P>(i) for the channels [0, n): in packets P of Eigen's width, then the rest one
// scalar at a time (Eigen's packet functions take scalars too, with the same rounding)
template <typename S, typename F>
void over_channels(Index n, F&& f) {
  using Packet = typename Eigen::internal::packet_traits<S>::type;
  constexpr Index w = Eigen::internal::unpacket_traits<Packet>::size;
  Index i = 0;
  for (; i + w <= n; i += w) f.template operator()<Packet>(i);
  for (; i < n; ++i) f.template operator()<S>(i);
}

// v[xi][0, n) = (Bt d)_xi: d the tile's 6 input steps, ld apart
template <typename S>
void input_tile(const S* d, Index ld, Index n, const std::array<S*, 6>& v) {
  over_channels<S>(n, [&]<typename P>(Index i) {
    using namespace Eigen::internal;
    const P d0 = ploadu<P>(d + i), d1 = ploadu<P>(d + ld + i), d2 = ploadu<P>(d + 2 * ld + i),
            d3 = ploadu<P>(d + 3 * ld + i), d4 = ploadu<P>(d + 4 * ld + i),
            d5 = ploadu<P>(d + 5 * ld + i);
    const P four = pset1<P>(S(4)), five = pset1<P>(S(5)), two = pset1<P>(S(2));
    pstoreu(v[0] + i, padd(psub(pmul(four, d0), pmul(five, d2)), d4));
    pstoreu(v[1] + i, psub(padd(d3, d4), pmul(four, padd(d1, d2))));
    pstoreu(v[2] + i, padd(psub(d4, d3), pmul(four, psub(d1, d2))));
    const P a = psub(d4, d2), b = pmul(two, psub(d3, d1));
    pstoreu(v[3] + i, padd(a, b));
    pstoreu(v[4] + i, psub(a, b));
    pstoreu(v[5] + i, padd(psub(pmul(four, d1), pmul(five, d3)), d5));
  });
}

// y's 4 output steps, ld apart, = At m, plus nothing (the bias comes with the last copy)
template <typename S>
void output_tile(const std::array<const S*, 6>& m, Index n, S* y, Index ld) {
  over_channels<S>(n, [&]<typename P>(Index i) {
    using namespace Eigen::internal;
    const P m0 = ploadu<P>(m[0] + i), m1 = ploadu<P>(m[1] + i), m2 = ploadu<P>(m[2] + i),
            m3 = ploadu<P>(m[3] + i), m4 = ploadu<P>(m[4] + i), m5 = ploadu<P>(m[5] + i);
    const P s12 = padd(m1, m2), d12 = psub(m1, m2), s34 = padd(m3, m4), d34 = psub(m3, m4);
    pstoreu(y + i, padd(padd(m0, s12), s34));
    pstoreu(y + ld + i, padd(d12, pmul(pset1<P>(S(2)), d34)));
    pstoreu(y + 2 * ld + i, padd(s12, pmul(pset1<P>(S(4)), s34)));
    pstoreu(y + 3 * ld + i, padd(padd(d12, pmul(pset1<P>(S(8)), d34)), m5));
  });
}

// dm[xi][0, n) = (A e)_xi: e the tile's 4 output steps' gradients, ld apart
template <typename S>
void output_gradient_tile(const S* e, Index ld, Index n, const std::array<S*, 6>& dm) {
  over_channels<S>(n, [&]<typename P>(Index i) {
    using namespace Eigen::internal;
    const P e0 = ploadu<P>(e + i), e1 = ploadu<P>(e + ld + i), e2 = ploadu<P>(e + 2 * ld + i),
            e3 = ploadu<P>(e + 3 * ld + i);
    const P a = padd(e0, e2), b = padd(e1, e3);
    const P c = padd(e0, pmul(pset1<P>(S(4)), e2));
    const P d = padd(pmul(pset1<P>(S(2)), e1), pmul(pset1<P>(S(8)), e3));
    pstoreu(dm[0] + i, e0);
    pstoreu(dm[1] + i, padd(a, b));
    pstoreu(dm[2] + i, psub(a, b));
    pstoreu(dm[3] + i, padd(c, d));
    pstoreu(dm[4] + i, psub(c, d));
    pstoreu(dm[5] + i, e3);
  });
}

// the tile's 6 input steps' gradients, ld apart, += B dv
template <typename S>
void input_gradient_tile(const std::array<const S*, 6>& dv, Index n, S* dd, Index ld) {
  over_channels<S>(n, [&]<typename P>(Index i) {
    using namespace Eigen::internal;
    const P v0 = ploadu<P>(dv[0] + i), v1 = ploadu<P>(dv[1] + i), v2 = ploadu<P>(dv[2] + i),
            v3 = ploadu<P>(dv[3] + i), v4 = ploadu<P>(dv[4] + i), v5 = ploadu<P>(dv[5] + i);
    const P two = pset1<P>(S(2)), four = pset1<P>(S(4)), five = pset1<P>(S(5));
    const P s12 = padd(v1, v2), s34 = padd(v3, v4), d12 = psub(v1, v2), d34 = psub(v3, v4);
    auto add = [&](Index q, P term) {
      pstoreu(dd + q * ld + i, padd(ploadu<P>(dd + q * ld + i), term));
    };
    add(0, pmul(four, v0));
    add(1, padd(psub(pmul(two, pnegate(d34)), pmul(four, d12)), pmul(four, v5)));
    add(2, psub(psub(pnegate(pmul(five, v0)), pmul(four, s12)), s34));
    add(3, psub(padd(d12, pmul(two, d34)), pmul(five, v5)));
    add(4, padd(padd(v0, s12), s34));
    add(5, v5);
  });
}

#pragma GCC diagnostic pop

// the output channels the weights' transforms take at a time, in buffers on the stack, so that
// a training step allocates nothing (nn_layers.h)
constexpr Index kChunk = 64;

// out[0, n) = sum_q m[q] in[q][0, n) over the nonzero m[q], in q order
template <typename S, std::size_t N>
void combine(const std::array<S, N>& m, const std::array<const S*, N>& in, Index n, S* out) {
  using Vec = Eigen::Array<S, Eigen::Dynamic, 1>;
  Eigen::Map<Vec> o(out, n);
  o.setZero();
  for (std::size_t q = 0; q < N; ++q) {
    if (m[q] != S(0)) o += m[q] * Eigen::Map<const Vec>(in[q], n);
  }
}

template <typename S>
Eigen::Map<const Mat<S>> block(const S* data, Index rows, Index cols, Index xi) {
  return {data + xi * rows * cols, rows, cols};
}
template <typename S>
Eigen::Map<Mat<S>> block(S* data, Index rows, Index cols, Index xi) {
  return {data + xi * rows * cols, rows, cols};
}

// one sample's steps, time-major (a column of channels per step), for the input's span or the
// output's tiles: one buffer of the larger size, so that it is never reallocated
template <typename S>
S* steps(const Correlation& c, Mat<S>& buffer) {
  buffer.resize(std::max(c.c_in, c.c_out) * c.span(), 1);
  return buffer.data();
}

}  // namespace detail

// u (c_out x 6 c_in), block xi = columns [xi c_in, (xi + 1) c_in): U_xi(o, i) = sum_j G(xi, j)
// K(o, i, j)
template <typename S>
void transform_weights(const Correlation& c, const S* p, Mat<S>& u) {
  const KernelLayout& k = c.kernel;
  u.resize(c.c_out, kPoints * c.c_in);
  S taps[kTaps][detail::kChunk];  // the three taps of up to kChunk output channels
  for (Index i = 0; i < c.c_in; ++i) {
    for (Index o0 = 0; o0 < c.c_out; o0 += detail::kChunk) {
      const Index n = std::min(detail::kChunk, c.c_out - o0);
      for (Index j = 0; j < kTaps; ++j)
        for (Index o = 0; o < n; ++o)
          taps[j][o] = p[k.offset + (o0 + o) * k.o_stride + i * k.i_stride + j * k.j_stride];
      for (Index xi = 0; xi < kPoints; ++xi) {
        detail::combine<S, 3>(
            kG<S>[xi], { taps[0], taps[1], taps[2] }, n, u.col(xi * c.c_in + i).data() + o0);
      }
    }
  }
}

// y (c_out l_y x batch) = the correlation of x (c_in l_x x batch) with the kernel whose
// transform is u, plus bias. v keeps the transformed input for backward (c_in x 6 T batch,
// block xi's column n T + t: sample n's tile t); m and steps are work space. The products go
// through buffers when given
template <typename S>
void forward(const Correlation& c, const S* u, const S* bias, const Mat<S>& x, Mat<S>& y, Mat<S>& v,
             Mat<S>& m, Mat<S>& steps, GemmBuffers<S>* buffers) {
  const Index batch = x.cols(), tiles = c.tiles(), tb = tiles * batch;
  const Index copied = std::min(c.l_x, c.span() - c.pad);
  S* st = detail::steps(c, steps);
  // V = Bt d, tile by tile, from the sample's steps -pad ... span - pad - 1 (zero outside x)
  v.resize(c.c_in, kPoints * tb);
  std::fill(st, st + c.c_in * c.span(), S(0));
  for (Index n = 0; n < batch; ++n) {
    nn::detail::transpose(x.col(n).data(), c.l_x, copied, c.c_in, st + c.pad * c.c_in, c.c_in);
    for (Index t = 0; t < tiles; ++t) {
      std::array<S*, 6> out;
      for (Index xi = 0; xi < kPoints; ++xi) out[xi] = v.col(xi * tb + n * tiles + t).data();
      detail::input_tile(st + kOutputs * t * c.c_in, c.c_in, c.c_in, out);
    }
  }
  m.resize(c.c_out, kPoints * tb);
  for (Index xi = 0; xi < kPoints; ++xi) {
    product(buffers, detail::block(u, c.c_out, c.c_in, xi), detail::block(v.data(), c.c_in, tb, xi),
            detail::block(m.data(), c.c_out, tb, xi), false);
  }
  // y = At M + bias, tile by tile into the sample's output steps, then channel-major
  y.resize(c.c_out * c.l_y, batch);
  for (Index n = 0; n < batch; ++n) {
    for (Index t = 0; t < tiles; ++t) {
      std::array<const S*, 6> in;
      for (Index xi = 0; xi < kPoints; ++xi) in[xi] = m.col(xi * tb + n * tiles + t).data();
      detail::output_tile(in, c.c_out, st + kOutputs * t * c.c_out, c.c_out);
    }
    nn::detail::transpose(st, c.c_out, c.c_out, c.l_y, y.col(n).data(), c.l_y, bias);
  }
}

// given dL/dy and forward's v: adds dL/dK to the kernel in g (not the bias's gradient) and,
// when dx is given, sets dL/dx. dm, dv, du and steps are work space
template <typename S>
void backward(const Correlation& c, const S* u, const Mat<S>& v, const Mat<S>& dy, S* g, Mat<S>* dx,
              Mat<S>& dm, Mat<S>& dv, Mat<S>& du, Mat<S>& steps, GemmBuffers<S>* buffers) {
  const Index batch = dy.cols(), tiles = c.tiles(), tb = tiles * batch;
  // dM = A dL/dy, tile by tile (the outputs past l_y have none)
  S* st = detail::steps(c, steps);
  dm.resize(c.c_out, kPoints * tb);
  std::fill(st, st + c.c_out * kOutputs * tiles, S(0));
  for (Index n = 0; n < batch; ++n) {
    nn::detail::transpose(dy.col(n).data(), c.l_y, c.l_y, c.c_out, st, c.c_out);
    for (Index t = 0; t < tiles; ++t) {
      std::array<S*, 6> out;
      for (Index xi = 0; xi < kPoints; ++xi) out[xi] = dm.col(xi * tb + n * tiles + t).data();
      detail::output_gradient_tile(st + kOutputs * t * c.c_out, c.c_out, c.c_out, out);
    }
  }
  if (dx) {
    // dV_xi = U_xi^T dM_xi, then dL/dx = B dV, each input step summing its tiles in order
    dv.resize(c.c_in, kPoints * tb);
    for (Index xi = 0; xi < kPoints; ++xi) {
      product(buffers, detail::block(u, c.c_out, c.c_in, xi).transpose(),
              detail::block(dm.data(), c.c_out, tb, xi), detail::block(dv.data(), c.c_in, tb, xi),
              false);
    }
    const Index copied = std::min(c.l_x, c.span() - c.pad);
    dx->resize(c.c_in * c.l_x, batch);
    for (Index n = 0; n < batch; ++n) {
      std::fill(st, st + c.c_in * c.span(), S(0));
      for (Index t = 0; t < tiles; ++t) {
        std::array<const S*, 6> in;
        for (Index xi = 0; xi < kPoints; ++xi) in[xi] = dv.col(xi * tb + n * tiles + t).data();
        detail::input_gradient_tile(in, c.c_in, st + kOutputs * t * c.c_in, c.c_in);
      }
      nn::detail::transpose(st + c.pad * c.c_in, c.c_in, c.c_in, copied, dx->col(n).data(), c.l_x);
    }
  }
  // dU_xi = dM_xi V_xi^T, then dL/dK(:, i, j) += sum_xi G(xi, j) dU_xi(:, i)
  du.resize(c.c_out, kPoints * c.c_in);
  for (Index xi = 0; xi < kPoints; ++xi) {
    product(buffers, detail::block(dm.data(), c.c_out, tb, xi),
            detail::block(v.data(), c.c_in, tb, xi).transpose(),
            detail::block(du.data(), c.c_out, c.c_in, xi), false);
  }
  const KernelLayout& k = c.kernel;
  S tap[detail::kChunk];  // one tap's gradient for up to kChunk output channels
  for (Index i = 0; i < c.c_in; ++i) {
    for (Index o0 = 0; o0 < c.c_out; o0 += detail::kChunk) {
      const Index n = std::min(detail::kChunk, c.c_out - o0);
      std::array<const S*, 6> in;
      for (Index xi = 0; xi < kPoints; ++xi) in[xi] = du.col(xi * c.c_in + i).data() + o0;
      for (Index j = 0; j < kTaps; ++j) {
        std::array<S, 6> g_t;  // row j of G^T
        for (Index xi = 0; xi < kPoints; ++xi) g_t[xi] = kG<S>[xi][j];
        detail::combine<S, 6>(g_t, in, n, tap);
        S* gk = g + k.offset + i * k.i_stride + j * k.j_stride;
        for (Index o = 0; o < n; ++o) gk[(o0 + o) * k.o_stride] += tap[o];
      }
    }
  }
}

}  // namespace ruda::nn::winograd
