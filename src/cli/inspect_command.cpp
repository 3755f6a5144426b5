// `aiauv-sim inspect`: every term of eq. (1b) and the thruster map for one state, so a user
// can check a robot description before simulating it. The --json form is a stable contract
// for scripts (docs/cli.md).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "aiauv/actuation/thruster_map.hpp"
#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/mass_matrix.hpp"
#include "aiauv/app/exit_codes.hpp"
#include "aiauv/io/input_error.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/io/state_loader.hpp"
#include "aiauv/math/rotation.hpp"
#include "cli/commands.hpp"
#include "cli/json_writer.hpp"

namespace aiauv::cli {
namespace {

struct InspectOptions {
  std::string robot_path, state_path;
  bool json = false;
};

struct InspectResult {
  MatX M, B;
  VecX bias, drag, restoring;
  int rank_T = 0;
  std::vector<Transform> link_poses;
};

InspectResult evaluate(const RobotModel& model, const PlantState& state) {
  DynamicsWorkspace ws(model);
  updateKinematics(model, ws, state.config);
  updateVelocities(model, ws, state.zeta);
  computeMassMatrix(model, ws);
  computeBiasForce(model, ws);
  computeDragForce(model, ws);
  computeRestoringForce(model, ws);
  computeActuationMatrix(model, ws);
  return {ws.mass_matrix,     ws.actuation_matrix,           ws.bias_force,  ws.drag_force,
          ws.restoring_force, thrusterMatrixRank(model, ws), ws.T_world_link};
}

/// Names the first term with a non-finite entry, or "" when every term is finite.
std::string nonFiniteTerm(const InspectResult& r) {
  if (!r.M.allFinite()) return "the mass matrix M";
  if (!r.bias.allFinite()) return "the bias C(q,zeta) zeta";
  if (!r.drag.allFinite()) return "the drag D(q,zeta) zeta";
  if (!r.restoring.allFinite()) return "the restoring forces g(q,R)";
  if (!r.B.allFinite()) return "the actuation matrix B";
  for (const Transform& pose : r.link_poses)
    if (!pose.p.allFinite() || !pose.R.allFinite()) return "a link pose";
  return "";
}

void writeJson(const RobotModel& model, const InspectResult& r) {
  JsonWriter w(std::cout);
  w.beginObject();
  w.key("robot").value(model.name());
  w.key("base_link").value(model.link(model.baseLink()).name);
  w.key("num_joints").value(model.numJoints());
  w.key("num_thrusters").value(model.numThrusters());
  w.key("M").matrix(r.M);
  w.key("bias").vector(r.bias);
  w.key("drag").vector(r.drag);
  w.key("restoring").vector(r.restoring);
  w.key("B").matrix(r.B);
  w.key("rank_T").value(r.rank_T);
  w.key("links").beginArray();
  for (int i = 0; i < model.numLinks(); ++i) {
    w.beginObject();
    w.key("name").value(model.link(i).name);
    w.key("position").vector(r.link_poses[i].p);
    w.key("rotation").matrix(r.link_poses[i].R);
    w.key("euler").vector(eulerZYXFromRotation(r.link_poses[i].R));
    w.endObject();
  }
  w.endArray();
  w.endObject();
  std::cout << "\n";
}

// Rounding residue (|x| below 1e-12 of the largest entry) prints as 0, and -0 as 0: the text
// form is for reading; --json keeps every digit.
double tidy(double x, double scale) {
  return std::abs(x) <= 1e-12 * scale ? 0.0 : x;
}

void printVector(const char* title, const VecX& v) {
  const double scale = v.size() ? v.cwiseAbs().maxCoeff() : 0.0;
  std::printf("%s\n ", title);
  for (Eigen::Index i = 0; i < v.size(); ++i)
    std::printf(" %10.4g", tidy(v[i], scale));
  std::printf("\n\n");
}

void printMatrix(const char* title, const MatX& m) {
  const double scale = m.size() ? m.cwiseAbs().maxCoeff() : 0.0;
  std::printf("%s (%ld x %ld)\n", title, static_cast<long>(m.rows()), static_cast<long>(m.cols()));
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    std::printf(" ");
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      std::printf(" %9.4g", tidy(m(r, c), scale));
    std::printf("\n");
  }
  std::printf("\n");
}

void writeText(const RobotModel& model, const InspectResult& r) {
  double mass = 0.0, length = 0.0;
  for (const LinkModel& l : model.links()) {
    mass += l.mass_kg;
    length += l.length_m;
  }
  std::printf("robot %s: %d links (%.3f m, %.2f kg), %d joints, %d thrusters, base link %s\n\n",
              model.name().c_str(), model.numLinks(), length, mass, model.numJoints(),
              model.numThrusters(), model.link(model.baseLink()).name.c_str());
  std::printf("link poses (inertial frame)\n  %-12s %10s %10s %10s %10s %10s %10s\n", "link",
              "x [m]", "y [m]", "z [m]", "roll [rad]", "pitch", "yaw");
  for (int i = 0; i < model.numLinks(); ++i) {
    const Vec3 e = eulerZYXFromRotation(r.link_poses[i].R);
    const Vec3& p = r.link_poses[i].p;
    std::printf("  %-12s %10.4f %10.4f %10.4f %10.4f %10.4f %10.4f\n", model.link(i).name.c_str(),
                p.x(), p.y(), p.z(), e.x(), e.y(), e.z());
  }
  std::printf("\n");
  printMatrix("mass matrix M (incl. added mass)", r.M);
  printVector("bias C(q,zeta) zeta", r.bias);
  printVector("drag D(q,zeta) zeta", r.drag);
  printVector("restoring g(q,R)", r.restoring);
  printMatrix("actuation matrix B = [T 0; T_q I]", r.B);
  std::printf("rank T = %d of 6%s\n", r.rank_T,
              r.rank_T < 6 ? " (some base directions cannot be actuated by thrusters here)" : "");
}

}  // namespace

void registerInspect(CLI::App& app, int& exit_status) {
  auto opts = std::make_shared<InspectOptions>();
  CLI::App* cmd = app.add_subcommand(
      "inspect", "Print link poses, M, bias, drag, restoring, B and rank T for one state");
  cmd->add_option("robot", opts->robot_path, "Robot description (YAML)")->required();
  cmd->add_option("--state", opts->state_path,
                  "State file (YAML: position, quaternion|euler, joint_angles, velocity)")
      ->required();
  cmd->add_flag("--json", opts->json, "Print one JSON object instead of tables");
  cmd->callback([opts, &exit_status]() {
    const RobotModel model = loadRobotModel(opts->robot_path);
    const PlantState state = loadPlantState(opts->state_path, model);
    const InspectResult r = evaluate(model, state);
    // Plausibility ranges keep inputs finite, but their combination may still overflow:
    // printing inf or NaN as a successful result would hide it.
    if (const std::string term = nonFiniteTerm(r); !term.empty())
      throw InputError(opts->state_path, "", 0,
                       term + " is not finite for this robot and state (values too large?)");
    if (opts->json)
      writeJson(model, r);
    else
      writeText(model, r);
    exit_status = exit_code::kOk;
  });
}

}  // namespace aiauv::cli
