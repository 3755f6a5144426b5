#pragma once
// Closed forms and bounds behind the SRMTP's hot path (srmtp.cpp), each replacing a general
// algorithm on small matrices whose structure is known; tests/kinematic_control/test_srmtp_fast_paths.cpp checks
// each against the algorithm it replaces.
#include <type_traits>
#include <vector>

#include "aiauv/math/types.hpp"

namespace aiauv::srmtp_detail {

/// The lower triangle of G = A A^T from At = A^T (the rows of A are the columns of At).
void gramFromTransposed(const Eigen::Ref<const MatX>& At, Eigen::Ref<MatX> G);

/// ||L^-1||_F^2 for a lower-triangular L with a positive diagonal (choleskyFactorInPlace's
/// factor; only the lower triangle is read). For G = L L^T, 1 / ||L^-1||_F^2 <= lambda_min(G)
/// (as ||G^-1||_2 = ||L^-1||_2^2 <= ||L^-1||_F^2), tight within a factor n: a lower bound of the
/// smallest eigenvalue from the Cholesky factor, no eigen-solver. scratch: n entries.
double inverseFrobeniusSquared(const Eigen::Ref<const MatX>& L, Eigen::Ref<VecX> scratch);

/// The columns c_r of a selection J, each row r exactly the unit row e_{c_r}^T (one entry 1.0,
/// the others 0.0) with distinct c_r; empty if J is not one. For such J, J J^T = I (its Cholesky
/// factor I), J^T y scatters y into the columns (scatterRows) and the projection
/// v - J^T (J J^T)^-1 J v zeroes them (zeroEntries): the arithmetic of the general forms on
/// these operands, exactly for finite operands (up to the sign of zero; a NaN or inf in v or y
/// stays in its own entry instead of spreading, and still reaches zeta_r through it).
std::vector<int> selectedColumns(const MatX& J);

/// out = J^T y for the selection J of `columns`.
inline void scatterRows(const std::vector<int>& columns, const VecX& y, VecX& out) {
  out.setZero();
  for (size_t r = 0; r < columns.size(); ++r)
    out[columns[r]] = y[static_cast<Eigen::Index>(r)];
}

/// v <- (I - J^T J) v for the selection J of `columns`.
inline void zeroEntries(const std::vector<int>& columns, VecX& v) {
  for (int c : columns)
    v[c] = 0.0;
}

/// f(std::integral_constant<int, M>{}) with M = m for m = 1..6 (the SRMTP's task and stack
/// rows: loops of that length unroll and keep their operands in registers), M = 0 otherwise
/// (the size at run time).
template <typename F>
inline void withSmallSize(Eigen::Index m, F&& f) {
  switch (m) {
    case 1: return f(std::integral_constant<int, 1>{});
    case 2: return f(std::integral_constant<int, 2>{});
    case 3: return f(std::integral_constant<int, 3>{});
    case 4: return f(std::integral_constant<int, 4>{});
    case 5: return f(std::integral_constant<int, 5>{});
    case 6: return f(std::integral_constant<int, 6>{});
    default: return f(std::integral_constant<int, 0>{});
  }
}

/// The lower triangle of G = J J^T (J: m x n, column-major) as a sum over J's columns in
/// order, accumulated in a local array (no aliasing with J: in registers for m <= 6).
inline void gramOfRows(const MatX& J, MatX& G) {
  withSmallSize(J.rows(), [&](auto size) {
    constexpr int M = decltype(size)::value;
    const Eigen::Index m = M > 0 ? M : J.rows(), n = J.cols();
    if constexpr (M > 0) {
      double acc[M][M] = {};
      const double* col = J.data();
      for (Eigen::Index k = 0; k < n; ++k, col += M)
        for (int b = 0; b < M; ++b)
          for (int a = b; a < M; ++a)
            acc[a][b] += col[a] * col[b];
      for (int b = 0; b < M; ++b)
        for (int a = b; a < M; ++a)
          G(a, b) = acc[a][b];
    } else {
      G.setZero();
      double* g = G.data();
      for (Eigen::Index k = 0; k < n; ++k) {
        const double* col = J.data() + k * m;
        for (Eigen::Index b = 0; b < m; ++b)
          for (Eigen::Index a = b; a < m; ++a)
            g[a + b * m] += col[a] * col[b];
      }
    }
  });
}

/// How a product is stored: out = p, out += p or out -= p.
enum class Store { kSet, kAdd, kSubtract };

template <Store store>
inline void storeInto(double& out, double p) {
  if constexpr (store == Store::kSet) out = p;
  if constexpr (store == Store::kAdd) out += p;
  if constexpr (store == Store::kSubtract) out -= p;
}

// Products of the SRMTP's m x nv Jacobians and their nv x rows stacks with vectors, m and rows
// at most 6: Eigen's general matrix-vector kernel costs ~400 instructions a call at these sizes
// (15 calls per PID right-hand side). The short dimension's vector is copied into a local array
// first, so that the compiler keeps it in registers (no aliasing with the output). Other sizes
// go through Eigen.

/// out (store) A^T y for a wide A (m x n, m small): one dot product per column of A.
template <Store store>
inline void wideTransposedProduct(const MatX& A, const VecX& y, VecX& out) {
  withSmallSize(A.rows(), [&](auto size) {
    constexpr int M = decltype(size)::value;
    if constexpr (M == 0) {
      if constexpr (store == Store::kSet) out.noalias() = A.transpose() * y;
      if constexpr (store == Store::kAdd) out.noalias() += A.transpose() * y;
      if constexpr (store == Store::kSubtract) out.noalias() -= A.transpose() * y;
    } else {
      double x[M];
      for (int i = 0; i < M; ++i)
        x[i] = y[i];
      const double* col = A.data();
      for (Eigen::Index k = 0; k < A.cols(); ++k, col += M) {
        double s = col[0] * x[0];
        for (int i = 1; i < M; ++i)
          s += col[i] * x[i];
        storeInto<store>(out[k], s);
      }
    }
  });
}

/// out (store) A x for a wide A (m x n, m small): accumulated over A's columns in registers.
template <Store store>
inline void wideProduct(const MatX& A, const VecX& x, VecX& out) {
  withSmallSize(A.rows(), [&](auto size) {
    constexpr int M = decltype(size)::value;
    if constexpr (M == 0) {
      if constexpr (store == Store::kSet) out.noalias() = A * x;
      if constexpr (store == Store::kAdd) out.noalias() += A * x;
      if constexpr (store == Store::kSubtract) out.noalias() -= A * x;
    } else {
      double acc[M] = {};
      const double* col = A.data();
      for (Eigen::Index k = 0; k < A.cols(); ++k, col += M) {
        const double x_k = x[k];
        for (int i = 0; i < M; ++i)
          acc[i] += col[i] * x_k;
      }
      for (int i = 0; i < M; ++i)
        storeInto<store>(out[i], acc[i]);
    }
  });
}

/// out (store) A^T v for a tall A (n x r, r small): r dot products with A's columns.
template <Store store>
inline void tallTransposedProduct(const MatX& A, const VecX& v, VecX& out) {
  const Eigen::Index n = A.rows();
  const double* x = v.data();
  for (Eigen::Index c = 0; c < A.cols(); ++c) {
    const double* col = A.data() + c * n;
    double s = 0.0;
    for (Eigen::Index i = 0; i < n; ++i)
      s += col[i] * x[i];
    storeInto<store>(out[c], s);
  }
}

/// out (store) A z for a tall A (n x r, r small): one short dot product per row.
template <Store store>
inline void tallProduct(const MatX& A, const VecX& z, VecX& out) {
  withSmallSize(A.cols(), [&](auto size) {
    constexpr int R = decltype(size)::value;
    if constexpr (R == 0) {
      if constexpr (store == Store::kSet) out.noalias() = A * z;
      if constexpr (store == Store::kAdd) out.noalias() += A * z;
      if constexpr (store == Store::kSubtract) out.noalias() -= A * z;
    } else {
      double x[R];
      for (int c = 0; c < R; ++c)
        x[c] = z[c];
      const Eigen::Index n = A.rows();
      const double* a = A.data();
      for (Eigen::Index i = 0; i < n; ++i) {
        double s = a[i] * x[0];
        for (int c = 1; c < R; ++c)
          s += a[i + c * n] * x[c];
        storeInto<store>(out[i], s);
      }
    }
  });
}

}  // namespace aiauv::srmtp_detail
