#include "aiauv/dynamics/mass_matrix.hpp"

namespace aiauv {

void computeMassMatrix(const RobotModel& model, DynamicsWorkspace& ws) {
  const auto& tree = model.tree();
  const int n_edges = static_cast<int>(tree.size());
  for (int i = 0; i < model.numLinks(); ++i)
    ws.composite_inertia[i] = model.link(i).inertia;
  // Children come after their parents in the traversal, so a reverse sweep completes each
  // composite inertia before it is added to its parent's.
  for (int k = n_edges - 1; k >= 1; --k) {
    const TreeEdge& e = tree[k];
    // Edges without fixed rotations rotate about their (coordinate) joint axis only.
    const int axis = (e.pre_rotation_identity && !e.has_post) ? e.coordinate_axis : -1;
    addInertiaToParent(ws.T_parent_link[e.link], ws.composite_inertia[e.link], axis,
                       ws.composite_inertia[e.tree_parent]);
  }
  MatX& M = ws.mass_matrix;
  M.topLeftCorner<6, 6>() = ws.composite_inertia[model.baseLink()];
  for (int k = 1; k < n_edges; ++k) {
    const TreeEdge& e = tree[k];
    const int col = 6 + e.joint;
    // F: the wrench needed to accelerate the subtree at unit joint acceleration, carried
    // towards the base; each joint it passes gets its coupling entry S^T F.
    Vec6 F = ws.composite_inertia[e.link] * e.motion_subspace;
    M(col, col) = e.motion_subspace.dot(F);
    int child = k;
    while (tree[child].tree_parent != model.baseLink()) {
      const TreeEdge& ce = tree[child];
      F = wrenchToParent(ws.T_parent_link[ce.link], F);
      child = model.treeIndexOfLink(ce.tree_parent);
      const TreeEdge& pe = tree[child];
      M(6 + pe.joint, col) = M(col, 6 + pe.joint) = pe.motion_subspace.dot(F);
    }
    F = wrenchToParent(ws.T_parent_link[tree[child].link], F);
    M.block<6, 1>(0, col) = F;
    M.block<1, 6>(col, 0) = F.transpose();
  }
  ws.markComputed(Stage::kMassMatrix);
}

}  // namespace aiauv
