#include "tasks/run/npy.h"

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "engine/util/file_read.h"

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

std::size_t NpyArray::row_width() const {
  std::size_t w = 1;
  for (std::size_t i = 1; i < shape.size(); ++i) w *= shape[i];
  return w;
}

NpyArray parse_npy(const std::string& bytes, const std::string& source) {
  auto fail = [&](const std::string& what) {
    return std::runtime_error(source + ": not a readable .npy file (" + what + ")");
  };
  if (bytes.size() < 10 || bytes.compare(0, 6, "\x93NUMPY") != 0) throw fail("no .npy magic");
  const int major = static_cast<unsigned char>(bytes[6]);
  std::size_t header_length = 0, offset = 0;
  if (major == 1) {
    header_length = static_cast<unsigned char>(bytes[8]) |
                    static_cast<std::size_t>(static_cast<unsigned char>(bytes[9])) << 8;
    offset = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) throw fail("truncated header");
    for (int k = 0; k < 4; ++k)
      header_length |= static_cast<std::size_t>(static_cast<unsigned char>(bytes[8 + k]))
                       << (8 * k);
    offset = 12;
  } else {
    throw fail("version " + std::to_string(major));
  }
  if (bytes.size() < offset + header_length) throw fail("truncated header");
  const std::string header = bytes.substr(offset, header_length);

  // the header is a Python dict literal: find each key and read its value
  auto value_after = [&](const std::string& key) {
    const auto at = header.find("'" + key + "'");
    if (at == std::string::npos) throw fail("no " + key);
    const auto colon = header.find(':', at);
    const auto start = header.find_first_not_of(' ', colon + 1);
    if (colon == std::string::npos || start == std::string::npos) throw fail("no " + key);
    return start;
  };
  NpyArray a;
  std::size_t at = value_after("descr");
  const std::size_t close = header.find('\'', at + 1);
  if (header[at] != '\'' || close == std::string::npos) throw fail("descr");
  a.descr = header.substr(at + 1, close - at - 1);
  at = value_after("fortran_order");
  if (header.compare(at, 4, "True") == 0) throw fail("Fortran order");
  if (header.compare(at, 5, "False") != 0) throw fail("fortran_order");
  at = value_after("shape");
  const std::size_t end = header.find(')', at);
  if (header[at] != '(' || end == std::string::npos) throw fail("shape");
  std::stringstream dims(header.substr(at + 1, end - at - 1));
  std::string dim;
  std::size_t count = 1;
  while (std::getline(dims, dim, ',')) {
    const auto first = dim.find_first_not_of(' ');
    if (first == std::string::npos) continue;
    const auto last = dim.find_last_not_of(' ');
    const std::string digits = dim.substr(first, last - first + 1);
    // digits only, and few enough that they cannot overflow before the check below
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 18) {
      throw fail("shape");
    }
    a.shape.push_back(std::stoull(digits));
    count *= a.shape.back();
    // no dimension or count can exceed the file's bytes (this also stops overflow)
    if (a.shape.back() > bytes.size() || count > bytes.size()) throw fail("shape");
  }

  // the data, converted element by element
  const std::size_t width = a.descr == "|u1" ? 1 : 8;
  if (a.descr != "<f8" && a.descr != "<i8" && a.descr != "|u1") throw fail("dtype " + a.descr);
  const char* data = bytes.data() + offset + header_length;
  if (bytes.size() - offset - header_length != count * width) throw fail("data size");
  a.values.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    if (a.descr == "<f8") {
      std::memcpy(&a.values[i], data + 8 * i, 8);
    } else if (a.descr == "<i8") {
      std::int64_t v;
      std::memcpy(&v, data + 8 * i, 8);
      a.values[i] = static_cast<double>(v);
    } else {
      a.values[i] = static_cast<unsigned char>(data[i]);
    }
  }
  return a;
}

NpyArray read_npy(const std::string& path) { return parse_npy(read_file(path), path); }

}  // namespace ruda
