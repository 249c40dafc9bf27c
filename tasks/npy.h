// Writing .npy files (NumPy's format, version 1.0), which numpy.load reads without help.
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

}  // namespace ruda
