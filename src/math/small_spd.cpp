#include "aiauv/math/small_spd.hpp"

#include <cmath>

namespace aiauv {

bool solveSpd6InPlace(Mat6& A, Vec6& b) {
  // A Cholesky LL^T with divisions in both substitutions took ~10 % of ABA (its base solve
  // sits on the critical path of every evaluation).
  double d_inv[6];
  for (int j = 0; j < 6; ++j) {
    const double d = A(j, j);
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    d_inv[j] = 1.0 / d;
    // Trailing update with the unscaled column c = d L(:, j): A(i, k) -= c_i c_k / d.
    for (int k = j + 1; k < 6; ++k) {
      const double l_kj = A(k, j) * d_inv[j];
      for (int i = k; i < 6; ++i)
        A(i, k) -= A(i, j) * l_kj;
    }
    for (int i = j + 1; i < 6; ++i)
      A(i, j) *= d_inv[j];
  }
  for (int j = 0; j < 6; ++j)  // L y = b
    for (int i = j + 1; i < 6; ++i)
      b[i] -= A(i, j) * b[j];
  for (int j = 0; j < 6; ++j)  // D z = y
    b[j] *= d_inv[j];
  for (int j = 5; j >= 0; --j)  // L^T x = z
    for (int i = j + 1; i < 6; ++i)
      b[j] -= A(i, j) * b[i];
  return true;
}

}  // namespace aiauv
