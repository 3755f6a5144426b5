#pragma once
// Cholesky factorisation and solve for the small dense SPD systems of the dynamics (the 14 x 14
// mass matrix of the AIAUV). Column-oriented (right-looking) so the inner loops run over
// contiguous memory; roughly 2x faster than Eigen::LLT<MatrixXd> at this size, no allocation.
#include "aiauv/math/types.hpp"

namespace aiauv {

/// Overwrites the lower triangle of A with L, A = L L^T (the upper triangle is left as is).
/// Returns false if A is not (numerically) positive definite or not finite.
bool choleskyFactorInPlace(Eigen::Ref<MatX> A);

/// Solves L L^T x = b in place for the factor of choleskyFactorInPlace.
void choleskySolveInPlace(const Eigen::Ref<const MatX>& L, Eigen::Ref<VecX> b);

}  // namespace aiauv
