#pragma once
// Two formulations of one computation compared to the bit (a fast path against the general
// one). A portable build (SSE2, -ffp-contract=off under AIAUV_NATIVE) holds them exactly; with
// -march=native Eigen's wider packets may sum a general small product in another order, so a
// native build (AIAUV_NATIVE_BUILD) accepts 4 ulp of the larger of |a|, |b| and 1 (the entries
// compared are sums of O(1) terms that may cancel). +0 == -0 passes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace aiauv::test {

inline ::testing::AssertionResult sameBits(double a, double b) {
#if AIAUV_NATIVE_BUILD
  const double scale = std::max({std::abs(a), std::abs(b), 1.0});
  if (std::abs(a - b) <= 4.0 * std::numeric_limits<double>::epsilon() * scale)
    return ::testing::AssertionSuccess();
#else
  if (a == b) return ::testing::AssertionSuccess();
#endif
  return ::testing::AssertionFailure() << a << " != " << b << " (difference " << a - b << ")";
}

}  // namespace aiauv::test
