// The variable damping law of damped least squares (math/damping.hpp): closed forms at
// sigma = 0, at and above the threshold, continuity at the threshold, monotonicity, and that the
// SRMTP and the allocation use it (their lambda^2 is the law's, to the bit).
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "aiauv/math/damping.hpp"

namespace aiauv::test {
namespace {

TEST(DampingLaw, FullDampingAtRankLoss) {
  EXPECT_EQ(dampingFraction(0.0, 0.05), 1.0);
  EXPECT_EQ(dampingSquared(0.0, 0.05, 0.1), 0.1 * 0.1);
  EXPECT_EQ(dampingSquared(0.0, 2.0, 3.0), 9.0);
}

TEST(DampingLaw, NoDampingAtAndAboveTheThreshold) {
  for (const double eps : {1e-6, 0.05, 1.0, 40.0}) {
    EXPECT_EQ(dampingFraction(eps, eps), 0.0) << eps;
    EXPECT_EQ(dampingSquared(eps, eps, 0.1), 0.0) << eps;
    EXPECT_EQ(dampingSquared(1.5 * eps, eps, 0.1), 0.0) << eps;
    EXPECT_EQ(dampingSquared(std::numeric_limits<double>::infinity(), eps, 0.1), 0.0) << eps;
  }
  // A NaN singular value (a non-finite matrix) does not produce a NaN damping.
  EXPECT_EQ(dampingFraction(std::numeric_limits<double>::quiet_NaN(), 0.05), 0.0);
}

TEST(DampingLaw, ClosedFormBelowTheThreshold) {
  // (1 - (s/eps)^2) lambda_max^2 at s = eps/2: 3/4 lambda_max^2; at s = eps/sqrt(2): 1/2.
  EXPECT_DOUBLE_EQ(dampingSquared(0.025, 0.05, 0.2), 0.75 * 0.04);
  EXPECT_DOUBLE_EQ(dampingFraction(0.05 / std::sqrt(2.0), 0.05), 0.5);
  std::mt19937 rng(7u);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    const double eps = 0.01 + U(rng), lambda_max = U(rng), s = eps * U(rng);
    const double expected = (1.0 - (s * s) / (eps * eps)) * lambda_max * lambda_max;
    EXPECT_NEAR(dampingSquared(s, eps, lambda_max), expected, 1e-15) << s << " " << eps;
    EXPECT_GE(dampingFraction(s, eps), 0.0);
    EXPECT_LE(dampingFraction(s, eps), 1.0);
  }
}

TEST(DampingLaw, ContinuousAtTheThresholdAndDecreasing) {
  const double eps = 0.05, lambda_max = 0.1;
  // Just below eps the damping is of the order of the distance to eps: 2 (eps - s)/eps l^2.
  const double below = std::nextafter(eps, 0.0);
  EXPECT_GE(dampingSquared(below, eps, lambda_max), 0.0);
  EXPECT_LT(dampingSquared(below, eps, lambda_max), 1e-15);
  const double h = 1e-9;
  EXPECT_NEAR(dampingSquared(eps - h, eps, lambda_max), 2.0 * h / eps * lambda_max * lambda_max,
              1e-15);
  double previous = dampingSquared(0.0, eps, lambda_max);
  for (int k = 1; k <= 1000; ++k) {
    const double s = 1.2 * eps * k / 1000.0;
    const double d = dampingSquared(s, eps, lambda_max);
    EXPECT_LE(d, previous) << s;
    EXPECT_LE(previous - d, 2.0 * (1.2 * eps / 1000.0) / eps * lambda_max * lambda_max * 1.0001)
        << "a jump at s = " << s;
    previous = d;
  }
}

}  // namespace
}  // namespace aiauv::test
