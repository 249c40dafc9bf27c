// The run's random number generator: one per run, drawn from in an order that does not depend on
// threads, with distributions written out so every platform draws the same numbers.
#pragma once

#include <cstdint>
#include <random>
#include <sstream>
#include <string>

namespace ruda {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : gen_(seed) {}

  // uniform in [0, 1), 53 random bits
  double uniform() { return (gen_() >> 11) * 0x1.0p-53; }

  // uniform in [lo, hi)
  double uniform(double lo, double hi) { return lo + uniform() * (hi - lo); }

  // uniform integer in [0, n), n > 0, without modulo bias (Lemire's method)
  std::uint64_t below(std::uint64_t n) {
    for (;;) {
      std::uint64_t x = gen_();
      __uint128_t m = static_cast<__uint128_t>(x) * n;
      std::uint64_t low = static_cast<std::uint64_t>(m);
      if (low >= n || low >= (-n) % n) return static_cast<std::uint64_t>(m >> 64);
    }
  }

  // 64 raw bits
  std::uint64_t bits() { return gen_(); }

  // the generator's whole state as text, and back (checkpoints)
  std::string state() const {
    std::ostringstream s;
    s << gen_;
    return s.str();
  }
  void set_state(const std::string& text) {
    std::istringstream s(text);
    s >> gen_;
  }

 private:
  std::mt19937_64 gen_;
};

}  // namespace ruda
