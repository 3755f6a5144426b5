#pragma once
// Solves with the 6 x 6 symmetric positive definite matrices of the hot path (the floating
// base's articulated inertia in ABA, the allocation's damped Gram T T^T + lambda^2 I).
#include "aiauv/math/types.hpp"

namespace aiauv {

/// Solves A x = b in place for a symmetric positive definite 6 x 6 A (lower triangle read,
/// overwritten with the unit factor L of A = L D L^T; b becomes x). LDL^T without pivoting
/// and with the pivots' reciprocals kept: no square roots and 6 divisions. Returns false (A
/// and b then hold garbage) if a pivot is not positive or not finite; a NaN anywhere reaches
/// a later pivot.
bool solveSpd6InPlace(Mat6& A, Vec6& b);

}  // namespace aiauv
