#pragma once
// What `validate` and `inspect` share for writing robots and scenarios (docs/cli.md): the kind
// of an input file told by its top-level keys, command-line paths resolved as a scenario's
// references are, and the warning about base directions the thrusters cannot actuate.
#include <optional>
#include <string>
#include <vector>

#include "aiauv/app/scenario.hpp"
#include "aiauv/model/robot_model.hpp"

namespace aiauv::cli {

enum class InputKind { kScenario, kRobot, kState };

/// "scenario", "robot", "state".
const char* toString(InputKind kind);

/// The kind of a YAML input by its top-level keys (docs/cli.md, `validate`). Throws InputError
/// naming the file for a file that is not a map, whose keys belong to no kind, or to several.
InputKind inputKind(const std::string& path);

/// What a YAML input plainly is, without throwing: its top-level keys, and its kind when they
/// belong to exactly one kind (else none: missing, unreadable, not a map, no kind or several,
/// which the command's own loader then reports). `run` and `sweep` refuse a file of another
/// kind with this before their loaders would say "unknown key".
struct InputPeek {
  std::optional<InputKind> kind;
  std::vector<std::string> keys;
};
InputPeek peekInput(const std::string& path);

/// Throws InputError "a robot file: `run` takes a scenario ..." when `path` is plainly a file of
/// another kind than `expected`; `usage` says what the command takes and where to look.
void expectKind(const std::string& path, InputKind expected, const std::string& usage);

/// A file named on the command line, looked up like a scenario's file reference
/// (searchConfigPath with the working directory as the scenario's directory,
/// docs/scenario.md "Config files"): as given first, then $AIAUV_CONFIG_PATH, the configs/ of
/// the nearest enclosing directory, the build's configs/.
struct ResolvedInput {
  std::string path;    ///< as given when it exists there, else absolute
  std::string origin;  ///< the step of the search order that found it, or kAsGiven
  bool fallback = false;
};
inline constexpr const char* kAsGiven = "the path as given";
/// Throws InputError listing every candidate tried when nothing matches. `what` names the
/// expected content in the message ("robot").
ResolvedInput resolveInput(const std::string& given, const std::string& what);

/// The base directions (surge, sway, heave, roll, pitch, yaw, or a combination such as
/// "0.71 sway + 0.71 yaw") that the thruster block T of B(q) cannot produce at `config`; empty
/// when T has rank 6. `rank` receives the rank of T (thrusterMatrixRank).
std::vector<std::string> unactuatedDirections(const RobotModel& model, const Configuration& config,
                                              int& rank);

/// "roll", "roll and pitch", "surge, roll and yaw".
std::string directionList(const std::vector<std::string>& directions);

/// "WHERE: the thruster block T has rank 5 of 6 at POSE: roll cannot be actuated there ..."
/// for a robot with thrusters whose T is rank-deficient at `config`; "" otherwise.
std::string thrusterRankWarning(const RobotModel& model, const Configuration& config,
                                const std::string& where, const std::string& pose);

/// Whether the scenario drives its plant through the thrusters (an allocating dynamic
/// controller, or open-loop thrust schedules), so that their rank matters.
bool usesThrusters(const Scenario& scenario);

/// Where a scenario's robot comes from, for messages: its file, or "SCENARIO: robot" inline.
std::string robotOrigin(const Scenario& scenario);

}  // namespace aiauv::cli
