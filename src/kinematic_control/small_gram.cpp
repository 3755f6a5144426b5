#include "kinematic_control/small_gram.hpp"

namespace aiauv::srmtp_detail {

void gramFromTransposed(const Eigen::Ref<const MatX>& At, Eigen::Ref<MatX> G) {
  const Eigen::Index m = At.cols();
  for (Eigen::Index b = 0; b < m; ++b)
    for (Eigen::Index a = b; a < m; ++a)
      G(a, b) = At.col(a).dot(At.col(b));
}

std::vector<int> selectedColumns(const MatX& J) {
  std::vector<int> columns;
  std::vector<char> taken(static_cast<size_t>(J.cols()), 0);
  for (Eigen::Index r = 0; r < J.rows(); ++r) {
    int column = -1;
    for (Eigen::Index c = 0; c < J.cols(); ++c) {
      if (J(r, c) == 0.0) continue;
      if (J(r, c) != 1.0 || column >= 0 || taken[static_cast<size_t>(c)]) return {};
      column = static_cast<int>(c);
    }
    if (column < 0) return {};
    taken[static_cast<size_t>(column)] = 1;
    columns.push_back(column);
  }
  return columns;
}

double inverseFrobeniusSquared(const Eigen::Ref<const MatX>& L, Eigen::Ref<VecX> x) {
  // Column j of L^-1 by forward substitution from e_j (zero above row j), column-oriented.
  const Eigen::Index n = L.rows();
  double sum = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = j; i < n; ++i)
      x[i] = 0.0;
    x[j] = 1.0;
    for (Eigen::Index k = j; k < n; ++k) {
      const double x_k = x[k] / L(k, k);
      x[k] = x_k;
      sum += x_k * x_k;
      for (Eigen::Index i = k + 1; i < n; ++i)
        x[i] -= L(i, k) * x_k;
    }
  }
  return sum;
}

}  // namespace aiauv::srmtp_detail
