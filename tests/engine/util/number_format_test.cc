#include "engine/util/number_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace ruda {
namespace {

// what the tables wrote before format_number: an ostream's default notation at a precision
std::string streamed(double x, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << x;
  return s.str();
}

std::vector<double> sample_values() {
  using limits = std::numeric_limits<double>;
  std::vector<double> v = {0.0,
                           -0.0,
                           1,
                           -1,
                           0.1,
                           0.5,
                           2.5,
                           1.0 / 3,
                           -2.0 / 3,
                           123.456,
                           99999.95,
                           999999.5,
                           123456,
                           1234567,
                           1e-4,
                           1e-5,
                           0.0001234,
                           -7.25e-8,
                           1e15,
                           1e16,
                           1e21,
                           1e100,
                           -1e-300,
                           3.141592653589793,
                           limits::max(),
                           limits::lowest(),
                           limits::min(),
                           limits::denorm_min()};
  // and a spread of magnitudes and mantissas (a fixed seed: the same values every run)
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> mantissa(-10, 10);
  std::uniform_int_distribution<int> exponent(-30, 30);
  for (int i = 0; i < 2000; ++i) v.push_back(mantissa(rng) * std::pow(10.0, exponent(rng)));
  return v;
}

TEST(NumberFormatTest, EqualsAnOstreamsDefaultNotationAtEveryPrecision) {
  // why progress.csv and the tables kept their bytes when they moved to format_number
  for (double x : sample_values()) {
    for (int digits = 1; digits <= 17; ++digits) {
      ASSERT_EQ(format_number(x, digits), streamed(x, digits)) << x << " at " << digits;
    }
    ASSERT_EQ(format_number(x), streamed(x, 6)) << x;
  }
}

TEST(NumberFormatTest, KnownValues) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(1.0 / 3), "0.333333");
  EXPECT_EQ(format_number(1.0 / 3, 10), "0.3333333333");
  EXPECT_EQ(format_number(1234567), "1.23457e+06");
  EXPECT_EQ(format_number(1234567, 10), "1234567");
  EXPECT_EQ(format_number(1e-5), "1e-05");
  EXPECT_EQ(format_number(-0.0), "-0");
  EXPECT_EQ(format_number(2.5, 1), "2");  // round half to even, as printf
}

TEST(NumberFormatTest, NanIsEmptyForCsvReaders) {
  EXPECT_EQ(format_number(std::nan("")), "");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::quiet_NaN(), 10), "");
  EXPECT_EQ(format_fixed(std::nan(""), 3), "");
}

TEST(NumberFormatTest, InfinitiesAreWrittenAsAnOstreamWritesThem) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(format_number(inf), "inf");
  EXPECT_EQ(format_number(-inf), "-inf");
  EXPECT_EQ(format_number(inf, 10), streamed(inf, 10));
  EXPECT_EQ(format_number(-inf, 3), streamed(-inf, 3));
  EXPECT_EQ(format_fixed(inf, 2), "inf");
  EXPECT_EQ(format_fixed(-inf, 2), "-inf");
}

TEST(NumberFormatTest, FormatFixedGivesThatManyDecimals) {
  EXPECT_EQ(format_fixed(3.14159, 2), "3.14");
  EXPECT_EQ(format_fixed(3.14159, 0), "3");
  EXPECT_EQ(format_fixed(2, 3), "2.000");
  EXPECT_EQ(format_fixed(-0.125, 2), "-0.12");  // exactly representable: half to even
  EXPECT_EQ(format_fixed(1234567.891, 1), "1234567.9");
  EXPECT_EQ(format_fixed(1e-7, 3), "0.000");
  // the largest double has 309 digits before the point, all of them kept
  const std::string big = format_fixed(std::numeric_limits<double>::max(), 2);
  EXPECT_EQ(big.size(), 309u + 3u);
  EXPECT_EQ(big.substr(0, 6), "179769");
  EXPECT_EQ(big.substr(big.size() - 3), ".00");
  // and the same as an ostream's fixed notation
  for (double x : sample_values()) {
    if (std::abs(x) > 1e30) continue;
    std::ostringstream s;
    s << std::fixed << std::setprecision(4) << x;
    ASSERT_EQ(format_fixed(x, 4), s.str()) << x;
  }
}

}  // namespace
}  // namespace ruda
