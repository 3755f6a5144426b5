#include "aiauv/io/state_loader.hpp"

#include <cmath>
#include <sstream>

#include "aiauv/math/rotation.hpp"
#include "io/robot_yaml.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv {
namespace io {

// Plausibility ranges of state components (docs/robot-format.md, "Plausibility ranges").
constexpr double kMaxPosition_m = 1e6;
constexpr double kMaxAngle_rad = 1e3;
constexpr double kMaxVelocity = 1e3;  // m/s and rad/s

PlantState readPlantState(const YamlNode& node, const RobotModel& model) {
  node.checkKeys({"position", "quaternion", "euler", "joint_angles", "velocity"});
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
        Quat(rotationFromEulerZYX(euler->asVec3Bounded(kMaxAngle_rad))).normalized();
  }

  if (auto v = node.find("joint_angles")) {
    state.config.joint_angles_rad = v->asVecXBounded(model.numJoints(), kMaxAngle_rad);
  }
  if (auto v = node.find("velocity"))
    state.zeta = v->asVecXBounded(model.numVelocities(), kMaxVelocity);
  return state;
}

}  // namespace io

PlantState parsePlantState(const std::string& yaml_text, const std::string& source_name,
                           const RobotModel& model) {
  return io::rethrowYamlErrors(source_name, [&] {
    return io::readPlantState(io::parseString(yaml_text, source_name), model);
  });
}

PlantState loadPlantState(const std::string& path, const RobotModel& model) {
  return io::rethrowYamlErrors(path, [&] { return io::readPlantState(io::loadFile(path), model); });
}

}  // namespace aiauv
