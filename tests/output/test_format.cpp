// the series number format: byte for byte what std::to_chars gives with nine significant digits
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "playful/sim/output/recorder.hpp"

using namespace playful;

namespace {

std::string fast(double v) {
  char buf[64];
  return std::string(buf, sim::format_number(buf, v));
}

std::string standard(double v) {
  char buf[64];
  return std::string(buf,
                     std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 9).ptr);
}

}  // namespace

TEST(FormatNumber, SpecialValues) {
  const double inf = std::numeric_limits<double>::infinity();
  for (double v :
       {0.0, -0.0, 1.0, -1.0, 0.5, 0.05, 49.9, 1e9, 1e-5, 1e-4, 123456789.0, 1234567890.0, inf,
        -inf, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::denorm_min(),
        std::numeric_limits<double>::min(), std::numeric_limits<double>::max()})
    EXPECT_EQ(fast(v), standard(v)) << v;
}

TEST(FormatNumber, PowersOfTenAndRoundingEdges) {
  for (int e = -20; e <= 35; ++e) {
    const double p = std::stod("1e" + std::to_string(e));
    for (double v : {p, std::nextafter(p, 0.0), std::nextafter(p, 1e300), 9.999999995 * p,
                     9.9999999949999 * p, 9.99999999500001 * p, 1.0000000005 * p})
      for (double s : {v, -v}) EXPECT_EQ(fast(s), standard(s)) << s;
  }
}

TEST(FormatNumber, NineDigitDecimalsAndHalfwayPoints) {
  // values next to ...5 in the tenth digit, where rounding is decided by the last bits
  std::mt19937_64 rng(7);
  for (int i = 0; i < 100000; ++i) {
    const auto q = 100000000 + static_cast<long>(rng() % 900000000);
    const int e = static_cast<int>(rng() % 46) - 16;
    const double half = std::stod(std::to_string(q) + "5e" + std::to_string(e - 9));
    const double exact = std::stod(std::to_string(q) + "e" + std::to_string(e - 8));
    for (double v : {half, std::nextafter(half, 0.0), std::nextafter(half, 1e300), exact,
                     std::nextafter(exact, 0.0), std::nextafter(exact, 1e300)})
      ASSERT_EQ(fast(v), standard(v)) << v;
  }
}

TEST(FormatNumber, RandomValues) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> exponent(-16, 32);
  for (int i = 0; i < 1000000; ++i) {
    const double any = std::bit_cast<double>(rng());
    ASSERT_EQ(fast(any), standard(any)) << any;
    const double v = std::pow(10.0, exponent(rng)) * ((rng() & 1) ? 1 : -1);
    ASSERT_EQ(fast(v), standard(v)) << v;
  }
}
