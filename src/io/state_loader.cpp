#include "aiauv/io/state_loader.hpp"

#include <cmath>
#include <sstream>

#include "aiauv/math/rotation.hpp"
#include "io/robot_yaml.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv {
namespace io {

// Plausibility ranges of state components (docs/robot-format.md, "Plausibility ranges of state
// files"); angles: YamlNode::kMaxAngle_rad.
constexpr double kMaxPosition_m = 1e6;
constexpr double kMaxVelocity = 1e3;  // m/s and rad/s

std::vector<std::string> jointAngleNames(const RobotModel& model) {
  std::vector<std::string> names;
  for (const JointModel& joint : model.joints())
    names.push_back("angle of joint '" + joint.name + "'");
  return names;
}

namespace {

/// zeta = [u v w, p q r, joint rates]: the first three in m/s, the others angular rates (a
/// number in rad/s or {deg_s: x}).
VecX readVelocity(const YamlNode& node, const RobotModel& model) {
  const int nv = model.numVelocities();
  if (!node.isSequence() || static_cast<int>(node.size()) != nv)
    node.asVecXBounded(nv, kMaxVelocity, zetaCount(model.numJoints()));  // the length error
  const std::vector<YamlNode> items = node.elements();
  VecX zeta(nv);
  for (int i = 0; i < nv; ++i) {
    const YamlNode& item = items[static_cast<std::size_t>(i)];
    zeta[i] = i < 3 ? item.asPlausibleDouble(kMaxVelocity) : item.asAngularRate(kMaxVelocity);
  }
  return zeta;
}

}  // namespace

PlantState readPlantState(const YamlNode& node, const RobotModel& model) {
  node.checkKeys(stateFileKeys());
  PlantState state = PlantState::zero(model);

  if (auto v = node.find("position"))
    state.config.p_world_base_m = v->asVec3Bounded(kMaxPosition_m);

  const std::optional<YamlNode> quaternion = node.find("quaternion");
  const std::optional<YamlNode> euler = node.find("euler");
  if (quaternion && euler) {
    // Point at whichever of the two comes second in the file.
    const YamlNode& second = euler->line() >= quaternion->line() ? *euler : *quaternion;
    second.fail("give the orientation as either 'quaternion' or 'euler', not both");
  }
  if (quaternion) {
    const Vec4 wxyz = quaternion->asVec4();
    const double norm = wxyz.norm();
    // Tolerate rounding in hand-written values, not a wrong quaternion.
    if (!(std::abs(norm - 1.0) <= 1e-3)) {
      std::ostringstream message;
      message << "the quaternion must have unit norm (within 1e-3), its norm is " << norm;
      quaternion->fail(message.str());
    }
    state.config.q_world_base = Quat(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized();
  }
  if (euler) {
    state.config.q_world_base =
        Quat(rotationFromEulerZYX(euler->asAngleList({"roll", "pitch", "yaw"}))).normalized();
  }

  if (auto v = node.find("joint_angles")) {
    state.config.joint_angles_rad = v->asAngleList(jointAngleNames(model), "one per joint");
  }
  if (auto v = node.find("velocity")) state.zeta = readVelocity(*v, model);
  return state;
}

}  // namespace io

PlantState parsePlantState(const std::string& yaml_text, const std::string& source_name,
                           const RobotModel& model) {
  return io::rethrowYamlErrors(source_name, [&] {
    return io::readPlantState(io::parseString(yaml_text, source_name), model);
  });
}

const std::vector<std::string>& stateFileKeys() {
  static const std::vector<std::string> keys = {"position", "quaternion", "euler", "joint_angles",
                                                "velocity"};
  return keys;
}

PlantState loadPlantState(const std::string& path, const RobotModel& model) {
  return io::rethrowYamlErrors(path, [&] { return io::readPlantState(io::loadFile(path), model); });
}

}  // namespace aiauv
