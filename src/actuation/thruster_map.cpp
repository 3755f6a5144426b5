#include "aiauv/actuation/thruster_map.hpp"

#include <Eigen/SVD>

#include "aiauv/actuation/actuator_moment.hpp"
#include "aiauv/dynamics/stages.hpp"

namespace aiauv {

void computeActuationMatrix(const RobotModel& model, DynamicsWorkspace& ws) {
  MatX& B = ws.actuation_matrix;
  B.setZero();
  const Transform& T_wb = ws.T_world_link[model.baseLink()];
  for (int k = 0; k < model.numThrusters(); ++k) {
    const ThrusterModel& t = model.thruster(k);
    if (!t.appliesForce()) {  // a torque source: its pure moment only
      addPureMomentColumn(model, ws, t, B.col(k));
      continue;
    }
    const Transform& T_wi = ws.T_world_link[t.link];
    // Virtual work of a unit force e at point r: base twist part, then one entry per joint
    // between the base and the thruster's link.
    const Vec3 r = T_wi.apply(t.position_m);
    const Vec3 e = T_wi.R * t.direction;
    B.block<3, 1>(0, k).noalias() = T_wb.R.transpose() * e;
    B.block<3, 1>(3, k).noalias() = T_wb.R.transpose() * (r - T_wb.p).cross(e);
    model.forEachSupportingJoint(t.link, [&](int j) {
      B(6 + j, k) = ws.joint_axis_world[j].dot((r - ws.joint_point_world[j]).cross(e));
    });
    if (t.appliesPureMoment()) addPureMomentColumn(model, ws, t, B.col(k));  // rotor reaction
  }
  for (int j = 0; j < model.numJoints(); ++j)
    B(6 + j, model.numThrusters() + j) = 1.0;
  ws.markComputed(Stage::kActuationMatrix);
}

void ensureActuationMatrix(const RobotModel& model, DynamicsWorkspace& ws) {
  if (ws.isCurrent(Stage::kActuationMatrix)) return;
  ensure(model, ws, Stage::kKinematics);
  computeActuationMatrix(model, ws);
}

void applyActuationMatrix(const MatX& B, int num_thrusters, const Eigen::Ref<const VecX>& u,
                          Eigen::Ref<VecX> tau) {
  const Eigen::Index nv = B.rows(), nj = B.cols() - num_thrusters;
  tau.head(nv - nj).setZero();
  tau.tail(nj) = u.tail(nj);
  // Column by column: contiguous, and the sums in thruster order.
  for (int k = 0; k < num_thrusters; ++k)
    tau.noalias() += B.col(k) * u[k];
}

int thrusterMatrixRank(const RobotModel& model, const DynamicsWorkspace& ws, double rel_tol) {
  if (model.numThrusters() == 0) return 0;
  const MatX T = ws.actuation_matrix.topLeftCorner(6, model.numThrusters());
  Eigen::JacobiSVD<MatX> svd(T);
  const auto& sv = svd.singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i)
    if (sv[i] > rel_tol * sv[0]) ++rank;
  return rank;
}

}  // namespace aiauv
