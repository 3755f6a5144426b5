#include "io/state_schema.hpp"

#include <cmath>
#include <sstream>

#include "aiauv/math/rotation.hpp"
#include "io/robot_yaml.hpp"

namespace aiauv::io {

namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

Json bounded(double bound) {
  return Json::object().set("type", "number").set("minimum", -bound).set("maximum", bound);
}

/// {key: x}: a value in degrees (deg) or degrees per second (deg_s).
Json degrees(const char* key, Json value) {
  return Json::object()
      .set("type", "object")
      .set("properties", Json::object().set(key, std::move(value)))
      .set("required", Json::strings({key}))
      .set("additionalProperties", false);
}

Json anyOfTwo(Json a, Json b) {
  return Json::object().set("anyOf", Json::array().push(std::move(a)).push(std::move(b)));
}

/// One angle per joint: numbers or {deg: x}, or the whole list {deg: [...]}; the length is
/// the robot's.
Json jointAngles() {
  const double max_deg = YamlNode::kMaxAngle_rad * kDegPerRad;
  const Json angle = anyOfTwo(bounded(YamlNode::kMaxAngle_rad), degrees("deg", bounded(max_deg)));
  return anyOfTwo(
      Json::object().set("type", "array").set("items", angle),
      degrees("deg", Json::object().set("type", "array").set("items", bounded(max_deg))));
}

/// ζ: three velocities, then angular rates (numbers or {deg_s: x}); 6 + n entries.
Json velocity() {
  const Json rate =
      anyOfTwo(bounded(kMaxVelocity), degrees("deg_s", bounded(kMaxVelocity * kDegPerRad)));
  return Json::object()
      .set("type", "array")
      .set("prefixItems", Json::array()
                              .push(bounded(kMaxVelocity))
                              .push(bounded(kMaxVelocity))
                              .push(bounded(kMaxVelocity)))
      .set("items", rate)
      .set("minItems", 6);
}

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

using Schema = SectionSchema<PlantState, StateReadContext>;

Schema makeState() {
  using C = PlantState;
  using X = StateReadContext;
  Schema s("top");
  // The order of the keys is the order of the allowed-key list in messages.
  s.vec3("position", at(&C::config, &Configuration::p_world_base_m), "m", kMaxPosition_m,
         "origin of the base link in the inertial frame (z up)");
  s.rule([](const YamlNode& node, C&, const X&) {
    const std::optional<YamlNode> quaternion = node.find("quaternion");
    const std::optional<YamlNode> euler = node.find("euler");
    if (!quaternion || !euler) return;
    // Point at whichever of the two comes second in the file.
    const YamlNode& second = euler->line() >= quaternion->line() ? *euler : *quaternion;
    second.fail("give the orientation as either 'quaternion' or 'euler', not both");
  });
  Field<C, X>& quaternion = s.custom<Quat>(
      "quaternion", at(&C::config, &Configuration::q_world_base), FieldType::kVector, "",
      plausible(1.0 + kQuaternionNormTolerance),
      "orientation of the base link: rotates base-link coordinates into the inertial frame; "
      "normalised on load; not with `euler`",
      [](const YamlNode& n, const C&, const X&) {
        const Vec4 wxyz = n.asVec4();
        return Quat(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized();
      });
  quaternion.info.size = 4;
  quaternion.typeText("4 numbers, w x y z, of unit norm within 1e-3")
      .defaultText("identity")
      .checkWith([](const YamlNode& n, const C&, const X&) {
        const double norm = n.asVec4().norm();
        // Tolerate rounding in hand-written values, not a wrong quaternion.
        if (!(std::abs(norm - 1.0) <= kQuaternionNormTolerance)) {
          std::ostringstream message;
          message << "the quaternion must have unit norm (within 1e-3), its norm is " << norm;
          n.fail(message.str());
        }
      });
  Field<C, X>& euler = s.custom<Quat>(
      "euler", at(&C::config, &Configuration::q_world_base), FieldType::kAngleList, "rad",
      plausible(YamlNode::kMaxAngle_rad),
      "the same orientation as ZYX Euler angles, R = Rz(yaw) Ry(pitch) Rx(roll); not with "
      "`quaternion`",
      [](const YamlNode& n, const C&, const X&) {
        return Quat(rotationFromEulerZYX(n.asAngleList({"roll", "pitch", "yaw"}))).normalized();
      });
  euler.info.element_names = {"roll", "pitch", "yaw"};
  euler.info.size = 3;
  euler.defaultText("zeros");
  s.custom<VecX>("joint_angles", at(&C::config, &Configuration::joint_angles_rad),
                 FieldType::kAngleList, "rad", plausible(YamlNode::kMaxAngle_rad),
                 "joint angles in joint order",
                 [](const YamlNode& n, const C&, const X& context) {
                   return VecX(n.asAngleList(jointAngleNames(*context.model), "one per joint"));
                 })
      .typeText(
          "n angles (n = the robot's number of joints), each |angle| ≤ 2π, or "
          "`{deg: [...]}`")
      .json(jointAngles())
      .defaultText("zeros");
  s.custom<VecX>("velocity", at(&C::zeta), FieldType::kVector, "m/s, rad/s",
                 plausible(kMaxVelocity),
                 "ζ = [u v w p q r] of the base link in its own frame, then the n joint rates",
                 [](const YamlNode& n, const C&, const X& context) {
                   return readVelocity(n, *context.model);
                 })
      .typeText("6 + n numbers, each |x| ≤ " + docNumber(kMaxVelocity) +
                " (the angular entries also `{deg_s: x}`)")
      .json(velocity())
      .defaultText("zeros");
  return s;
}

}  // namespace

std::vector<std::string> jointAngleNames(const RobotModel& model) {
  std::vector<std::string> names;
  for (const JointModel& joint : model.joints())
    names.push_back("angle of joint '" + joint.name + "'");
  return names;
}

const Schema& stateSchema() {
  static const Schema s = makeState();
  return s;
}

std::vector<SectionInfo> stateSections() {
  return {stateSchema().info()};
}

Json stateSectionJsonSchema() {
  Json s = jsonSchema(stateSchema().info());
  // The rule of the section: one form of the orientation.
  s.set("not", Json::object().set("required", Json::strings({"quaternion", "euler"})));
  return s;
}

Json stateJsonSchema() {
  Json s = Json::object()
               .set("$schema", "https://json-schema.org/draft/2020-12/schema")
               .set("title", "aiauv-sim state")
               .set("description",
                    "A state file of aiauv-sim (docs/robot-format.md, \"State files\"), generated "
                    "by `aiauv-sim schema state` from the loader's declarations; the lengths of "
                    "joint_angles and velocity depend on the robot");
  return s.merge(stateSectionJsonSchema());
}

}  // namespace aiauv::io
