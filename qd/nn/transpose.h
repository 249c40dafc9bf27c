// A block transposed in registers, the copy every layout change between the layers' products
// goes through.
#pragma once

#include <Eigen/Core>

namespace ruda::nn {

namespace detail {

// gcc warns that a template argument of vector type (Eigen's packets) drops its alignment
// attribute; Eigen silences the same warning in its own headers
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wignored-attributes"

// dst(c, r) = src(r, c), plus bias[r] when given: src a rows x cols column-major block with
// leading dimension lds, dst its transpose with leading dimension ldd. In tiles of one packet
// square, transposed in registers, so that both sides are read and written contiguously
template <typename S>
void transpose(const S* src, Eigen::Index lds, Eigen::Index rows, Eigen::Index cols, S* dst,
               Eigen::Index ldd, const S* bias = nullptr) {
  using Eigen::Index;
  using Packet = typename Eigen::internal::packet_traits<S>::type;
  constexpr Index w = Eigen::internal::unpacket_traits<Packet>::size;
  Index r_end = 0, c_end = 0;
  if constexpr (w > 1) {
    r_end = rows - rows % w;
    c_end = cols - cols % w;
    for (Index c0 = 0; c0 < c_end; c0 += w) {
      for (Index r0 = 0; r0 < r_end; r0 += w) {
        Eigen::internal::PacketBlock<Packet, w> tile;
        for (Index q = 0; q < w; ++q)
          tile.packet[q] = Eigen::internal::ploadu<Packet>(src + r0 + (c0 + q) * lds);
        Eigen::internal::ptranspose(tile);
        for (Index q = 0; q < w; ++q) {
          if (bias) {
            tile.packet[q] =
                Eigen::internal::padd(tile.packet[q], Eigen::internal::pset1<Packet>(bias[r0 + q]));
          }
          Eigen::internal::pstoreu(dst + c0 + (r0 + q) * ldd, tile.packet[q]);
        }
      }
    }
  }
  // the edges: the last rows % w rows, then the last cols % w columns
  auto one = [&](Index r, Index c) {
    dst[c + r * ldd] = bias ? src[r + c * lds] + bias[r] : src[r + c * lds];
  };
  for (Index c = 0; c < c_end; ++c)
    for (Index r = r_end; r < rows; ++r) one(r, c);
  for (Index c = c_end; c < cols; ++c)
    for (Index r = 0; r < rows; ++r) one(r, c);
}

#pragma GCC diagnostic pop

}  // namespace detail

}  // namespace ruda::nn
