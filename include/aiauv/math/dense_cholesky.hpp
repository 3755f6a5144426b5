#pragma once
// Cholesky factorisation and solve for the small dense SPD systems of the dynamics (the 14 x 14
// mass matrix of the AIAUV). Column-oriented (right-looking) so the inner loops run over
// contiguous memory; in place on a workspace matrix, no allocation. Speed at 14 x 14 (factor and
// solve, bench/bench_dynamics.cpp BM_MassMatrixSolve*, Release, median CPU time of 3 repetitions
// on a shared 2-vCPU machine, README "Performance"): ~655 ns, on par with Eigen::LLT<MatrixXd>
// (~665 ns: 1.0-1.03x) and ~1.15x faster than Eigen::LDLT<MatrixXd> (~755 ns). n = 14 (the
// paper's robots) runs the same loops with the size fixed at compile time: 0.82x of that
// (docs/performance.md), the same results to the bit; so do n = 1-6 (the SRMTP's Grams).
#include "aiauv/math/types.hpp"

namespace aiauv {

/// Overwrites the lower triangle of A with L, A = L L^T (the upper triangle is left as is).
/// Returns false if A is not (numerically) positive definite or not finite.
bool choleskyFactorInPlace(Eigen::Ref<MatX> A);

/// Solves L L^T x = b in place for the factor of choleskyFactorInPlace.
void choleskySolveInPlace(const Eigen::Ref<const MatX>& L, Eigen::Ref<VecX> b);

}  // namespace aiauv
