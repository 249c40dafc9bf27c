// Little binary encoding for checkpoints and MPI messages: fixed-width values in the machine's
// byte order (little-endian on every target we build for), length-prefixed arrays, and a
// reader that refuses to read past the end.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace ruda {

class BinaryWriter {
 public:
  template <typename T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <typename T>
  void array(const T* data, std::size_t n) {
    value<std::uint64_t>(n);
    bytes_.append(reinterpret_cast<const char*>(data), n * sizeof(T));
  }
  template <typename T>
  void vector(const std::vector<T>& v) {
    array(v.data(), v.size());
  }
  void text(const std::string& s) { array(s.data(), s.size()); }
  template <typename M>
  void matrix(const M& m) {
    value<std::int64_t>(m.rows());
    value<std::int64_t>(m.cols());
    bytes_.append(reinterpret_cast<const char*>(m.data()), m.size() * sizeof(typename M::Scalar));
  }
  const std::string& bytes() const { return bytes_; }
  // room for `size` bytes up front, so that a message of known size is built in one allocation
  void reserve(std::size_t size) { bytes_.reserve(size); }
  // the bytes, moved out
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class BinaryReader {
 public:
  // what names the bytes in errors: "SOURCE: corrupt WHAT (detail)"
  BinaryReader(const std::string& bytes, std::string source, std::string what = "checkpoint")
      : bytes_(bytes), source_(std::move(source)), what_(std::move(what)) {}

  template <typename T>
  T value() {
    T v;
    take(&v, sizeof v);
    return v;
  }
  template <typename T>
  std::vector<T> vector() {
    const auto n = value<std::uint64_t>();
    if (n > (bytes_.size() - pos_) / sizeof(T)) fail("an array longer than the file");
    std::vector<T> v(n);
    take(v.data(), n * sizeof(T));
    return v;
  }
  std::string text() {
    auto v = vector<char>();
    return {v.begin(), v.end()};
  }
  template <typename M>
  M matrix() {
    const auto rows = value<std::int64_t>(), cols = value<std::int64_t>();
    // a vector or fixed-size type holds only its own shape (Eigen would assert, or worse)
    if ((M::RowsAtCompileTime != -1 && rows != M::RowsAtCompileTime) ||
        (M::ColsAtCompileTime != -1 && cols != M::ColsAtCompileTime)) {
      fail("a matrix of the wrong shape");
    }
    if (rows < 0 || cols < 0 ||
        (cols > 0 && static_cast<std::uint64_t>(rows) >
                         (bytes_.size() - pos_) / sizeof(typename M::Scalar) / cols)) {
      fail("a matrix larger than the file");
    }
    M m(rows, cols);
    take(m.data(), m.size() * sizeof(typename M::Scalar));
    return m;
  }
  std::size_t position() const { return pos_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(source_ + ": corrupt " + what_ + " (" + what + ")");
  }

 private:
  void take(void* out, std::size_t n) {
    if (n == 0) return;  // an empty vector's data() may be null, which memcpy must not see
    if (n > bytes_.size() - pos_) fail("truncated");
    std::memcpy(out, bytes_.data() + pos_, n);
    pos_ += n;
  }
  const std::string& bytes_;
  std::string source_, what_;
  std::size_t pos_ = 0;
};

// FNV-1a, 64 bits: detects truncated or damaged checkpoints, and differing model files
inline std::uint64_t fnv1a(const char* data, std::size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 0x100000001b3ull;
  }
  return h;
}

}  // namespace ruda
