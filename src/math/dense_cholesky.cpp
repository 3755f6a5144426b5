#include "aiauv/math/dense_cholesky.hpp"

#include <cmath>

namespace aiauv {

namespace {

// Raw column-major loops: at n = 14 the per-column Eigen block expressions cost more than the
// arithmetic, and these loops vectorise as they stand. N > 0 fixes the size at compile time
// (the loops unroll; the operations and their order are the same, so are the results), N = 0
// takes it at run time.
template <Eigen::Index N>
bool factor(Eigen::Index n_runtime, Eigen::Index ld, double* a) {
  const Eigen::Index n = N > 0 ? N : n_runtime;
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

template <Eigen::Index N>
void solve(Eigen::Index n_runtime, Eigen::Index ld, const double* l, double* x) {
  const Eigen::Index n = N > 0 ? N : n_runtime;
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

// The Eelume-type robots of the paper: 6 + 8 joints.
constexpr Eigen::Index kUnrolledSize = 14;

}  // namespace

// The sizes fixed at compile time: the mass matrix and the kinematic layer's small Grams (a
// task's J J^T, a level's stack: 1-6 rows in the case study), which run at every right-hand
// side and where the run-time loop bounds cost as much as the arithmetic.
bool choleskyFactorInPlace(Eigen::Ref<MatX> A) {
  const Eigen::Index ld = A.outerStride();
  double* a = A.data();
  switch (A.rows()) {
    case 1: return factor<1>(0, ld, a);
    case 2: return factor<2>(0, ld, a);
    case 3: return factor<3>(0, ld, a);
    case 4: return factor<4>(0, ld, a);
    case 5: return factor<5>(0, ld, a);
    case 6: return factor<6>(0, ld, a);
    case kUnrolledSize: return factor<kUnrolledSize>(0, ld, a);
    default: return factor<0>(A.rows(), ld, a);
  }
}

void choleskySolveInPlace(const Eigen::Ref<const MatX>& L, Eigen::Ref<VecX> b) {
  const Eigen::Index ld = L.outerStride();
  const double* l = L.data();
  double* x = b.data();
  switch (L.rows()) {
    case 1: return solve<1>(0, ld, l, x);
    case 2: return solve<2>(0, ld, l, x);
    case 3: return solve<3>(0, ld, l, x);
    case 4: return solve<4>(0, ld, l, x);
    case 5: return solve<5>(0, ld, l, x);
    case 6: return solve<6>(0, ld, l, x);
    case kUnrolledSize: return solve<kUnrolledSize>(0, ld, l, x);
    default: return solve<0>(L.rows(), ld, l, x);
  }
}

}  // namespace aiauv
