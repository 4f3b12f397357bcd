// The 2-decimal number format of sense messages: the fast path of append_fixed2 against
// to_chars' fixed notation (append_fixed2_exact), byte for byte.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "simspark/detail/wire.hpp"

namespace gaitswarm::simspark::detail {
namespace {

std::string fast(double v) {
  std::string s;
  append_fixed2(s, v);
  return s;
}
std::string exact(double v) {
  std::string s;
  append_fixed2_exact(s, v);
  return s;
}

TEST(WireFormat, Fixed2KnownValues) {
  EXPECT_EQ(fast(0.0), "0.00");
  EXPECT_EQ(fast(-0.0), "-0.00");
  EXPECT_EQ(fast(-1e-9), "-0.00");
  EXPECT_EQ(fast(1.005), exact(1.005));  // 1.00499999999999989...: "1.00"
  EXPECT_EQ(fast(1.005), "1.00");
  EXPECT_EQ(fast(0.125), "0.12");        // exact tie, to even
  EXPECT_EQ(fast(0.375), "0.38");
  EXPECT_EQ(fast(-29.42), "-29.42");
  EXPECT_EQ(fast(106.87), "106.87");
  EXPECT_EQ(fast(99.995), exact(99.995));
  EXPECT_EQ(fast(9.999), "10.00");
  EXPECT_EQ(fast(1e300), exact(1e300));
  EXPECT_EQ(fast(std::numeric_limits<double>::infinity()), exact(std::numeric_limits<double>::infinity()));
  EXPECT_EQ(fast(std::nan("")), exact(std::nan("")));
}

TEST(WireFormat, Fixed2MatchesToCharsOnRandomAndNearTieValues) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mag(-8.0, 8.0);
  std::uniform_int_distribution<long long> cents(-10000000, 10000000);
  int compared = 0;
  for (int i = 0; i < 200000; ++i) {
    const double v = std::copysign(std::pow(10.0, mag(rng)), mag(rng));
    ASSERT_EQ(fast(v), exact(v)) << v;
    // x.xx5 and its neighbours: the values where a sloppy rounding would differ
    const double tie = (static_cast<double>(cents(rng)) + 0.5) / 100.0;
    for (double w : {tie, std::nextafter(tie, 0.0), std::nextafter(tie, 1e9), tie * (1 + 1e-15)}) {
      ASSERT_EQ(fast(w), exact(w)) << w;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 800000);
}

}  // namespace
}  // namespace gaitswarm::simspark::detail
