#pragma once
// Looking a registry entry up by the name a YAML scalar gives.
#include "aiauv/app/registry.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv::app {

/// The entry the node names. An unknown name fails at the node (file, line, key) with the
/// registered names in table order and the closest one ("did you mean ...?").
template <typename Entry>
const Entry& lookup(const Registry<Entry>& registry, const io::YamlNode& node) {
  return registry.entries()[node.asChoice(registry.names())];
}

}  // namespace aiauv::app
