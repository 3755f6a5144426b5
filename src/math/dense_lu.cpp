#include "aiauv/math/dense_lu.hpp"

#include <cmath>
#include <utility>

namespace aiauv {

namespace {

// Raw column-major loops as in dense_cholesky.cpp; N > 0 fixes the size at compile time (the
// same operations in the same order), N = 0 takes it at run time.
template <Eigen::Index N>
bool factor(Eigen::Index n_runtime, Eigen::Index ld, double* a, int* pivot) {
  const Eigen::Index n = N > 0 ? N : n_runtime;
  for (Eigen::Index k = 0; k < n; ++k) {
    double* col_k = a + k * ld;
    Eigen::Index p = k;
    double largest = std::abs(col_k[k]);
    for (Eigen::Index i = k + 1; i < n; ++i) {
      const double v = std::abs(col_k[i]);
      if (v > largest) {
        largest = v;
        p = i;
      }
    }
    pivot[k] = static_cast<int>(p);
    if (!(largest > 0.0) || !std::isfinite(largest)) return false;
    if (p != k)
      for (Eigen::Index j = 0; j < n; ++j)
        std::swap(a[k + j * ld], a[p + j * ld]);
    const double inv = 1.0 / col_k[k];
    for (Eigen::Index i = k + 1; i < n; ++i)
      col_k[i] *= inv;
    // Trailing update: A(k+1:, j) -= L(k+1:, k) U(k, j), column by column.
    for (Eigen::Index j = k + 1; j < n; ++j) {
      double* col_j = a + j * ld;
      const double u_kj = col_j[k];
      for (Eigen::Index i = k + 1; i < n; ++i)
        col_j[i] -= u_kj * col_k[i];
    }
  }
  return true;
}

template <Eigen::Index N>
void solve(Eigen::Index n_runtime, Eigen::Index ld, const double* lu, const int* pivot, double* x) {
  const Eigen::Index n = N > 0 ? N : n_runtime;
  for (Eigen::Index k = 0; k < n; ++k)
    if (pivot[k] != k) std::swap(x[k], x[pivot[k]]);
  // L y = P b (unit diagonal, column-oriented).
  for (Eigen::Index j = 0; j < n; ++j) {
    const double* col = lu + j * ld;
    const double y = x[j];
    for (Eigen::Index i = j + 1; i < n; ++i)
      x[i] -= y * col[i];
  }
  // U x = y (column-oriented back substitution).
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    const double* col = lu + j * ld;
    const double y = x[j] / col[j];
    x[j] = y;
    for (Eigen::Index i = 0; i < j; ++i)
      x[i] -= y * col[i];
  }
}

constexpr Eigen::Index kUnrolledSize = 14;  // the Eelume-type robots: 6 + 8 joints

}  // namespace

bool luFactorInPlace(Eigen::Ref<MatX> A, std::vector<int>& pivot) {
  const Eigen::Index n = A.rows();
  pivot.resize(static_cast<size_t>(n));
  if (A.cols() != n) return false;
  if (n == kUnrolledSize) return factor<kUnrolledSize>(0, A.outerStride(), A.data(), pivot.data());
  return factor<0>(n, A.outerStride(), A.data(), pivot.data());
}

void luSolveInPlace(const Eigen::Ref<const MatX>& lu, const std::vector<int>& pivot,
                    Eigen::Ref<VecX> b) {
  if (lu.rows() == kUnrolledSize)
    solve<kUnrolledSize>(0, lu.outerStride(), lu.data(), pivot.data(), b.data());
  else
    solve<0>(lu.rows(), lu.outerStride(), lu.data(), pivot.data(), b.data());
}

}  // namespace aiauv
