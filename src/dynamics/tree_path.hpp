#pragma once
// The joints between two links of the kinematic tree, for Jacobians of a tree re-rooted at a
// link (jacobians.cpp, jacobian_rates.cpp). With supp(i) the joints from the base link to link
// i, the twist of link i seen from link c is that of c plus the joints of supp(i) \ supp(c)
// (moving i away from c: sign +1) minus those of supp(c) \ supp(i) (moving c: sign -1); the
// common joints (the path from the base to the nearest common ancestor) cancel.
#include "aiauv/model/robot_model.hpp"

namespace aiauv::dynamics_detail {

/// M = 0 column by column (Eigen's setZero on a strided Ref peels alignment per column).
inline void setZero(Eigen::Ref<MatX> M) {
  for (Eigen::Index c = 0; c < M.cols(); ++c) {
    double* col = M.col(c).data();
    for (Eigen::Index r = 0; r < M.rows(); ++r)
      col[r] = 0.0;
  }
}

/// Calls visit(edge, sign) for each tree edge on the path from link `link` to link `root`
/// (not through the base unless it lies on the path), the edge's child carrying the joint's
/// axis: sign +1 for the joints supporting `link` only, -1 for those supporting `root` only.
template <typename Visit>
void forEachJointBetween(const RobotModel& model, int link, int root, Visit&& visit) {
  const auto& tree = model.tree();
  // The joints shared by both paths are those from the base to the nearest common ancestor:
  // its depth, found by walking the deeper link up to the other's depth, then both together.
  const auto parentOf = [&](int i) {
    return tree[static_cast<size_t>(model.treeIndexOfLink(i))].tree_parent;
  };
  int a = link, b = root;
  int depth_a = model.supportDepth(a), depth_b = model.supportDepth(b);
  for (; depth_a > depth_b; --depth_a) a = parentOf(a);
  for (; depth_b > depth_a; --depth_b) b = parentOf(b);
  while (a != b) {
    a = parentOf(a);
    b = parentOf(b);
    --depth_a;
  }
  const size_t common = static_cast<size_t>(depth_a);
  const size_t to_link = static_cast<size_t>(model.supportDepth(link));
  const size_t to_root = static_cast<size_t>(model.supportDepth(root));
  const auto walk = [&](int from, size_t edges, double sign) {
    int k = model.treeIndexOfLink(from);
    for (size_t n = 0; n < edges; ++n) {
      const TreeEdge& e = tree[static_cast<size_t>(k)];
      visit(e, sign);
      k = model.treeIndexOfLink(e.tree_parent);
    }
  };
  walk(link, to_link - common, 1.0);
  walk(root, to_root - common, -1.0);
}

}  // namespace aiauv::dynamics_detail
