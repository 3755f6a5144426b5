// The small LU with partial pivoting (math/dense_lu.hpp) against Eigen's PartialPivLU: the same
// pivots and factors to rounding, solutions with the residual of a backward-stable solve, at
// the compile-time size 14 and at run-time sizes, on matrices that need pivoting; singular
// input is refused.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "aiauv/math/dense_lu.hpp"

namespace aiauv {
namespace {

MatX randomMatrix(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  MatX a(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      a(i, j) = U(rng);
  return a;
}

TEST(DenseLu, FactorsAndSolvesAsEigensPartialPivLu) {
  std::mt19937 rng(17);
  for (int n : {1, 2, 3, 7, 14, 20}) {
    for (int trial = 0; trial < 20; ++trial) {
      const MatX a = randomMatrix(n, rng);
      MatX lu = a;
      std::vector<int> pivot;
      ASSERT_TRUE(luFactorInPlace(lu, pivot));
      const Eigen::PartialPivLU<MatX> ref(a);
      // The same row choices give the same factors up to rounding.
      EXPECT_LT((lu - ref.matrixLU()).cwiseAbs().maxCoeff(), 1e-12) << "n = " << n;
      VecX b = randomMatrix(n, rng).col(0);
      VecX x = b;
      luSolveInPlace(lu, pivot, x);
      const VecX x_ref = ref.solve(b);
      EXPECT_LT((a * x - b).cwiseAbs().maxCoeff(), 1e-12 * a.cwiseAbs().maxCoeff() * n)
          << "n = " << n;
      EXPECT_LT((x - x_ref).cwiseAbs().maxCoeff(),
                1e-9 * std::max(1.0, x_ref.cwiseAbs().maxCoeff()));
    }
  }
}

TEST(DenseLu, PivotsWhereTheDiagonalIsZero) {
  // [[0, 1], [1, 0]] and a 14 x 14 permutation-like matrix: no step can divide by the diagonal.
  MatX a(2, 2);
  a << 0.0, 1.0, 1.0, 0.0;
  std::vector<int> pivot;
  MatX lu = a;
  ASSERT_TRUE(luFactorInPlace(lu, pivot));
  EXPECT_EQ(pivot[0], 1);
  VecX x(2);
  x << 3.0, 5.0;
  luSolveInPlace(lu, pivot, x);
  EXPECT_EQ(x[0], 5.0);
  EXPECT_EQ(x[1], 3.0);
  MatX p = MatX::Zero(14, 14);
  for (int i = 0; i < 14; ++i)
    p(i, (i + 5) % 14) = 1.0 + i;
  MatX lp = p;
  ASSERT_TRUE(luFactorInPlace(lp, pivot));
  VecX b = VecX::LinSpaced(14, 1.0, 14.0), y = b;
  luSolveInPlace(lp, pivot, y);
  EXPECT_LT((p * y - b).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(DenseLu, RefusesSingularAndNonFiniteMatrices) {
  std::vector<int> pivot;
  MatX s = MatX::Ones(14, 14);  // rank 1: the second column has no pivot
  EXPECT_FALSE(luFactorInPlace(s, pivot));
  MatX z = MatX::Zero(3, 3);
  EXPECT_FALSE(luFactorInPlace(z, pivot));
  MatX n = MatX::Identity(4, 4);
  n(2, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(luFactorInPlace(n, pivot));
}

}  // namespace
}  // namespace aiauv
