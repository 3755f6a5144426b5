#pragma once
// The rules a RobotDescription must satisfy to form a model, checked in one place
// (validateRobotDescription) with their tolerances stated once. The RobotModel constructor runs
// them; the YAML loader runs them too and turns a violation into file:line:key from the field
// it names (docs/robot-format.md).
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "aiauv/model/robot_description.hpp"

namespace aiauv {

namespace robot_tolerances {
/// Inertia and added-mass matrices are symmetric when max|M - M^T| <= this * max|M|: far above
/// the rounding of entries written with 16 digits, far below a typo.
constexpr double kSymmetryRelative = 1e-12;
/// A matrix that may be singular (added mass, the symmetric part of damping) is positive
/// semi-definite when its smallest eigenvalue is >= -this * max|M|: an eigen-solver's rounding
/// on an exactly singular matrix, not a negative mass.
constexpr double kSemiDefiniteRelative = 1e-9;
/// Axes and directions are normalised on load; a norm at or below this has no direction.
constexpr double kMinDirectionNorm = 1e-12;
}  // namespace robot_tolerances

/// A field of a robot description, as a robot file spells it.
struct RobotField {
  enum class Part { kRobot, kLink, kThruster };
  Part part = Part::kRobot;
  int index = -1;   ///< 0-based link or thruster index (kLink, kThruster)
  std::string key;  ///< below the part: "cb_above_cg_m", "joint.axis", "hull"; "" = the entry

  static RobotField robot(std::string key) { return {Part::kRobot, -1, std::move(key)}; }
  static RobotField link(int i, std::string key) { return {Part::kLink, i, std::move(key)}; }
  static RobotField thruster(int k, std::string key) {
    return {Part::kThruster, k, std::move(key)};
  }
  /// The key path in a robot file: "links[2].joint.axis", "thrusters[0]", "restoring".
  std::string path() const;
};

/// One broken rule: where, and why.
struct RobotRuleViolation {
  RobotField field;
  /// The key's presence is the problem (a key that must not be there, or a missing one), not
  /// its value: a file points at the key's line rather than its value's.
  bool about_key = false;
  /// The description does not hold the field (a required key that is missing).
  bool missing = false;
  /// Who the rule is about, for messages without a file ("link 'b'"); may be empty.
  std::string subject;
  /// The message at the field. With a related field: message, where that field is, tail.
  std::string message;
  std::optional<RobotField> related;
  std::string tail;

  /// The full message with `where(related)` in place ("line 3" in a file).
  std::string text(const std::function<std::string(const RobotField&)>& where) const;
  /// The full message with the related field's key path, prefixed by the subject.
  std::string describe() const;
};

/// Thrown for a description that cannot form a valid model. A violated robot rule carries its
/// structured form (violation()), from which the loader reports file, key and line.
class ModelError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
  /// key_path: where in a robot file the problem sits (e.g. "links[4].cg_m").
  ModelError(std::string key_path, const std::string& message)
      : std::invalid_argument(message), key_path_(std::move(key_path)) {}
  explicit ModelError(RobotRuleViolation violation);
  const std::string& keyPath() const { return key_path_; }
  const std::optional<RobotRuleViolation>& violation() const { return violation_; }

 private:
  std::string key_path_;
  std::optional<RobotRuleViolation> violation_;
};

/// A joint's name: its own, or "joint<number>" with number its 1-based position among the
/// joints (the non-root links in order).
std::string jointName(const JointDescription& joint, int number);

/// Checks every rule of docs/robot-format.md that involves more than one value or a derived
/// quantity (CG/CB, the separation against the radius, the hydrodynamic model's keys, the
/// inertia matrices, names, the tree, joints and actuators), in file order, and the signs a
/// description built in code may get wrong. Linear in the number of links. Throws ModelError
/// with a RobotRuleViolation at the first broken rule.
void validateRobotDescription(const RobotDescription& description);

}  // namespace aiauv
