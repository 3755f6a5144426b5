#include "aiauv/math/dense_cholesky.hpp"

#include <cmath>

namespace aiauv {

// Raw column-major loops: at n = 14 the per-column Eigen block expressions cost more than the
// arithmetic, and these loops vectorise as they stand.
bool choleskyFactorInPlace(Eigen::Ref<MatX> A) {
  const Eigen::Index n = A.rows(), ld = A.outerStride();
  double* a = A.data();
  for (Eigen::Index j = 0; j < n; ++j) {
    double* col_j = a + j * ld;
    const double d = col_j[j];
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    const double l_jj = std::sqrt(d);
    col_j[j] = l_jj;
    const double inv = 1.0 / l_jj;
    for (Eigen::Index i = j + 1; i < n; ++i)
      col_j[i] *= inv;
    // Trailing update, lower triangle only: A(k:, k) -= L(k:, j) L(k, j).
    for (Eigen::Index k = j + 1; k < n; ++k) {
      double* col_k = a + k * ld;
      const double l_kj = col_j[k];
      for (Eigen::Index i = k; i < n; ++i)
        col_k[i] -= l_kj * col_j[i];
    }
  }
  return true;
}

void choleskySolveInPlace(const Eigen::Ref<const MatX>& L, Eigen::Ref<VecX> b) {
  const Eigen::Index n = L.rows(), ld = L.outerStride();
  const double* l = L.data();
  double* x = b.data();
  // L y = b (column-oriented forward substitution).
  for (Eigen::Index j = 0; j < n; ++j) {
    const double* col = l + j * ld;
    const double y = x[j] / col[j];
    x[j] = y;
    for (Eigen::Index i = j + 1; i < n; ++i)
      x[i] -= y * col[i];
  }
  // L^T x = y (dot products with the contiguous columns of L).
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    const double* col = l + j * ld;
    double s = x[j];
    for (Eigen::Index i = j + 1; i < n; ++i)
      s -= col[i] * x[i];
    x[j] = s / col[j];
  }
}

}  // namespace aiauv
