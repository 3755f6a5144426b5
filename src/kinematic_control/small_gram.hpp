#pragma once
// Closed forms and bounds behind the SRMTP's hot path (srmtp.cpp), each replacing a general
// algorithm on small matrices whose structure is known; tests/test_srmtp_fast_paths.cpp checks
// each against the algorithm it replaces.
#include "aiauv/math/types.hpp"

namespace aiauv::srmtp_detail {

/// The lower triangle of G = A A^T from At = A^T (the rows of A are the columns of At).
void gramFromTransposed(const Eigen::Ref<const MatX>& At, Eigen::Ref<MatX> G);

/// ||L^-1||_F^2 for a lower-triangular L with a positive diagonal (choleskyFactorInPlace's
/// factor; only the lower triangle is read). For G = L L^T, 1 / ||L^-1||_F^2 <= lambda_min(G)
/// (as ||G^-1||_2 = ||L^-1||_2^2 <= ||L^-1||_F^2), tight within a factor n: a lower bound of the
/// smallest eigenvalue from the Cholesky factor, no eigen-solver. scratch: n entries.
double inverseFrobeniusSquared(const Eigen::Ref<const MatX>& L, Eigen::Ref<VecX> scratch);

/// The inverse of a base adjoint block Ad = [[E, F]; [0, E]] with E a rotation (the base
/// columns of a link's body Jacobian, dynamics/jacobians.hpp): [[E^T, -E^T F E^T]; [0, E^T]].
/// Returns false (Ad_inv untouched) if Ad does not have that block structure (lower-left block
/// not zero or the diagonal blocks differ); the caller then inverts it in general.
bool invertAdjointBlock(const Mat6& Ad, Mat6& Ad_inv);

}  // namespace aiauv::srmtp_detail
