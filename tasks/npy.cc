#include "tasks/npy.h"

#include <stdexcept>

namespace ruda {
namespace {

template <typename T>
std::string encode(const std::vector<T>& values, const std::vector<std::size_t>& shape,
                   const char* descr) {
  std::size_t count = 1;
  for (std::size_t s : shape) count *= s;
  if (count != values.size()) throw std::invalid_argument("npy: shape does not match the values");
  std::string dict = std::string("{'descr': '") + descr + "', 'fortran_order': False, 'shape': (";
  for (std::size_t i = 0; i < shape.size(); ++i) {
    dict += std::to_string(shape[i]) + (shape.size() == 1 || i + 1 < shape.size() ? "," : "");
    if (i + 1 < shape.size()) dict += " ";
  }
  dict += "), }";
  // magic (6) + version (2) + header length (2) + dict, padded with spaces to 64 bytes, then \n
  std::size_t total = 10 + dict.size() + 1;
  dict.append((64 - total % 64) % 64, ' ');
  dict += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  out += static_cast<char>(dict.size() & 0xff);
  out += static_cast<char>(dict.size() >> 8);
  out += dict;
  out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  return out;
}

}  // namespace

std::string npy_bytes(const std::vector<double>& v, const std::vector<std::size_t>& shape) {
  return encode(v, shape, "<f8");
}
std::string npy_bytes(const std::vector<std::int64_t>& v, const std::vector<std::size_t>& shape) {
  return encode(v, shape, "<i8");
}
std::string npy_bytes(const std::vector<std::uint8_t>& v, const std::vector<std::size_t>& shape) {
  return encode(v, shape, "|u1");
}

}  // namespace ruda
