#pragma once
// LU factorisation with partial (row) pivoting and its solve, for the small dense systems of
// the sliding_mode integrator's step equation (14 x 14 for the paper's robots, a factor per
// Newton iteration). The loops of dense_cholesky.hpp: column-oriented (right-looking), in place,
// no allocation, the paper's size fixed at compile time. Eigen's PartialPivLU<MatrixXd> takes
// about four times the instructions at 14 x 14 (its blocked driver and dynamic kernels).
#include <vector>

#include "aiauv/math/types.hpp"

namespace aiauv {

/// Overwrites A with L (unit lower, below the diagonal) and U (on and above it), P A = L U, the
/// row of the largest |entry| of each column as pivot; pivot[k] is the row swapped with row k
/// at step k (resized to n). Returns false if a pivot is 0 or not finite (A singular to working
/// precision or not finite); A is then partly factored.
bool luFactorInPlace(Eigen::Ref<MatX> A, std::vector<int>& pivot);

/// Solves A x = b in place for the factor and pivots of luFactorInPlace.
void luSolveInPlace(const Eigen::Ref<const MatX>& lu, const std::vector<int>& pivot,
                    Eigen::Ref<VecX> b);

}  // namespace aiauv
