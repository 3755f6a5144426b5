#pragma once
// Link references of robot and scenario files: a link's name, or its 1-based position in the
// robot's links list (docs/robot-format.md, "Link references"). One reader for every key that
// names a link (parent, base_link, a thruster's link, a task's link, coordinate_link).
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "io/yaml_reader.hpp"

namespace aiauv::io {

/// Whether text is a decimal integer, [+-]?[0-9]+ and nothing else ("7", "+7", "-1"; not "1x",
/// "0x1", "1.0", "" or " 1"), and if so its value when it lies in [min, max]. nullopt: not an
/// integer; an integer outside [min, max] (however long) gives out_of_range = true.
std::optional<int> parseDecimalInteger(const std::string& text, int min, int max,
                                       bool& out_of_range);

/// Index (0-based) of the link ref names among names: a plain scalar that is a decimal
/// integer is the 1-based position (quote a name that looks like a number), anything else a
/// name. index maps each name to its position (names are looked up linearly without it).
/// Throws an InputError at ref for a non-scalar, a number out of [1, names.size()] or an
/// unknown name (with the closest name as a suggestion).
int resolveLinkReference(const YamlNode& ref, const std::vector<std::string>& names,
                         const std::unordered_map<std::string, int>* index = nullptr);

}  // namespace aiauv::io
