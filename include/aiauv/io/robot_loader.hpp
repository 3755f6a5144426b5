#pragma once
// Loading robot descriptions from YAML (format: docs/robot-format.md). Every problem in the
// file is reported as an InputError naming the file, the key path and the line.
#include <string>
#include <vector>

#include "aiauv/io/input_error.hpp"
#include "aiauv/model/robot_description.hpp"
#include "aiauv/model/robot_model.hpp"

namespace aiauv {

/// Parses a robot description from YAML text; source_name stands in for the file name in
/// errors. Optional fields are left unset so that RobotModel applies its defaults.
RobotDescription parseRobotDescription(const std::string& yaml_text,
                                       const std::string& source_name);

/// Reads and parses a robot description file.
RobotDescription loadRobotDescription(const std::string& path);

/// Reads a robot file and builds the model. A ModelError of the constructor (a problem the
/// loader's own checks did not catch) becomes an InputError naming the file.
RobotModel loadRobotModel(const std::string& path);

/// The top-level keys of a robot file (the loader's key check; `validate` tells a robot file by
/// them).
const std::vector<std::string>& robotFileKeys();

/// parseRobotDescription followed by model construction, errors as in loadRobotModel.
RobotModel parseRobotModel(const std::string& yaml_text, const std::string& source_name);

}  // namespace aiauv
