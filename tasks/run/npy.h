// Writing .npy files (NumPy's format, version 1.0), which numpy.load reads without help, and
// reading back the ones we write.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ruda {

// the bytes of an .npy file holding a C-order array of `shape` with the given values
std::string npy_bytes(const std::vector<double>& values, const std::vector<std::size_t>& shape);
std::string npy_bytes(const std::vector<std::int64_t>& values,
                      const std::vector<std::size_t>& shape);
std::string npy_bytes(const std::vector<std::uint8_t>& values,
                      const std::vector<std::size_t>& shape);

// an array read from an .npy file: C order, little-endian float64, int64 or uint8
struct NpyArray {
  std::string descr;               // "<f8", "<i8" or "|u1"
  std::vector<std::size_t> shape;  // empty for a scalar
  std::vector<double> values;      // every element, converted to double

  std::size_t rows() const { return shape.empty() ? 1 : shape[0]; }
  std::size_t row_width() const;  // product of the shape after the first axis
};

// parses an .npy file's bytes; throws std::runtime_error naming `source` when the bytes are not
// an .npy file of a supported type (Fortran order, other dtypes, truncated data)
NpyArray parse_npy(const std::string& bytes, const std::string& source);

// reads and parses path; throws std::runtime_error naming it
NpyArray read_npy(const std::string& path);

}  // namespace ruda
