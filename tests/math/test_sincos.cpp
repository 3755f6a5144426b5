// The inline sinCos (math/sincos.hpp) of the joints' rotations against std::sin and std::cos:
// within one ulp (of the larger of the two results' ulps) over |x| <= 1e4, within 1e-22 in
// absolute terms at the doubles nearest the multiples of pi/2 (where the result is tiny and
// ulps are not the measure), and std's own values outside the inline range.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "aiauv/math/sincos.hpp"

namespace aiauv {
namespace {

/// |a - b| in units of the spacing of doubles at max(|a|, |b|).
double ulpDistance(double a, double b) {
  if (a == b) return 0.0;
  const double m = std::max(std::abs(a), std::abs(b));
  return std::abs(a - b) / (std::nextafter(m, std::numeric_limits<double>::infinity()) - m);
}

TEST(SinCos, WithinOneUlpOfStdOverTheInlineRange) {
  std::mt19937_64 rng(11u);
  for (double range : {0.8, 3.2, 100.0, 1e4}) {
    std::uniform_real_distribution<double> U(-range, range);
    double worst_sin = 0.0, worst_cos = 0.0;
    for (int k = 0; k < 200000; ++k) {
      const double x = U(rng);
      double s = 0.0, c = 0.0;
      sinCos(x, s, c);
      worst_sin = std::max(worst_sin, ulpDistance(s, std::sin(x)));
      worst_cos = std::max(worst_cos, ulpDistance(c, std::cos(x)));
    }
    EXPECT_LE(worst_sin, 1.0) << "|x| <= " << range;
    EXPECT_LE(worst_cos, 1.0) << "|x| <= " << range;
  }
}

// At the doubles nearest k pi/2 (and their neighbours) the reduction cancels: the absolute
// error is what the model sees.
TEST(SinCos, WithinAbsoluteBoundNearTheMultiplesOfHalfPi) {
  const double half_pi = std::acos(0.0);
  double worst = 0.0;
  for (int k = -6366; k <= 6366; ++k) {
    double x = k * half_pi;
    x = std::nextafter(std::nextafter(x, -1e5), -1e5);
    for (int step = 0; step < 5; ++step, x = std::nextafter(x, 1e5)) {
      double s = 0.0, c = 0.0;
      sinCos(x, s, c);
      worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
    }
  }
  EXPECT_LE(worst, 1e-22);
  EXPECT_GT(worst, 0.0);  // the points do exercise the cancellation
}

TEST(SinCos, QuadrantsSignsAndSpecialValues) {
  double s = 1.0, c = 0.0;
  sinCos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  EXPECT_FALSE(std::signbit(s));
  sinCos(-0.0, s, c);  // +0 (not std's -0: the sign of a zero changes no rotation)
  EXPECT_FALSE(std::signbit(s));
  EXPECT_EQ(c, 1.0);
  sinCos(1e-300, s, c);
  EXPECT_EQ(s, 1e-300);
  EXPECT_EQ(c, 1.0);
  for (double x : {0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, -1.0, -2.5, -4.0, -5.5}) {
    sinCos(x, s, c);
    EXPECT_NEAR(s, std::sin(x), 2.3e-16) << x;
    EXPECT_NEAR(c, std::cos(x), 2.3e-16) << x;
  }
  // Outside the inline range and for non-finite angles: std's values (NaN for NaN and inf).
  for (double x : {2e4, -1e9, 1e300}) {
    sinCos(x, s, c);
    EXPECT_EQ(s, std::sin(x)) << x;
    EXPECT_EQ(c, std::cos(x)) << x;
  }
  sinCos(std::numeric_limits<double>::quiet_NaN(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
  sinCos(std::numeric_limits<double>::infinity(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

}  // namespace
}  // namespace aiauv
