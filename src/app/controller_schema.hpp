#pragma once
// The declared keys of a scenario's `controller` section (docs/scenario.md, "controller"), each
// once (app/config_schema.hpp): `type`, the law's `library` and `gains` (read by the type's
// registry entry, controller_registry.hpp), `allocation` (a section of its own),
// `restoring_compensation` and `zeta_r_dot`. Which of them a type takes follows from its entry:
// the loader refuses the others with the key's own message, and the JSON Schema holds one
// if/then condition per type, with that type's gains.
#include <vector>

#include "aiauv/app/scenario.hpp"
#include "app/config_schema.hpp"

namespace aiauv::app {

/// `allocation` as read: its mode names the damping law or ideal actuation.
enum class AllocationMode { kDamped, kVariable, kIdeal };
struct AllocationSection {
  AllocationMode mode = AllocationMode::kDamped;
  AllocationOptions options;
};

const SectionSchema<Scenario>& controllerSchema();
const SectionSchema<AllocationSection>& allocationSchema();

/// Reads a controller section (a scenario's, or the file it references) for the controller's
/// model: the key check, the type, the keys it refuses and requires, its law, the settings.
void readControllerSection(const io::YamlNode& node, const RobotModel& controller_model,
                           Scenario& sc);

/// `controller`, `allocation` and each built-in law's `gains.<law>`, in the order of
/// docs/scenario.md.
std::vector<SectionInfo> controllerSections();

/// The JSON Schema of a controller section: its keys, and per type (an if/then on `type`) the
/// keys it refuses and requires and the schema of its gains.
Json controllerJsonSchema();

}  // namespace aiauv::app
