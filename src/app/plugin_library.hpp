#pragma once
// What the plug-in loaders of velocity laws (velocity_law_plugin.cpp) and of tasks
// (task_plugin.cpp) share: the library's path, dlopen and the entry point, the build checks,
// the provenance record and the parameters against their declarations. Every failure is an
// InputError at the scenario's keys (exit code 3).
#include <memory>
#include <string>

#include "aiauv/app/scenario.hpp"
#include "aiauv/control/velocity_law_plugin.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv::app {

/// The message of the exception being handled (inside a catch block).
std::string currentExceptionText();

/// A loaded library: the handle (closed when the last copy goes), its entry point and the
/// entry point's name.
struct OpenedPluginLibrary {
  std::shared_ptr<void> library;
  void* entry = nullptr;
  const char* symbol = nullptr;
};

/// Resolves library_node (a relative path is relative to the directory of the file holding it),
/// loads it and finds `symbol`, or else `older_symbol` (the entry point of an older interface
/// version the loader still accepts, when not null); fills rec.reference and rec.library.
/// `header` names the interface's header in the missing-symbol message.
OpenedPluginLibrary openPluginLibrary(const io::YamlNode& library_node, const char* symbol,
                                      const char* header, VelocityLawPluginRecord& rec,
                                      const char* older_symbol = nullptr);

/// Calls the entry point; what it throws is reported at library_node.
template <class Description>
const Description* callPluginEntry(const io::YamlNode& library_node, const OpenedPluginLibrary& lib,
                                   const std::string& library, const char* symbol) {
  using Entry = const Description* (*)();
  try {
    return reinterpret_cast<Entry>(lib.entry)();
  } catch (...) {
    library_node.fail("plug-in library " + library + ": " + symbol +
                      " threw: " + currentExceptionText());
  }
}

/// The interface version (`kind`: "velocity-law", "task") and the build against aiauv-sim's
/// `ours`; fills rec.name, interface_version, compiler and fnv1a64.
void checkPluginBuild(const io::YamlNode& library_node, const char* name,
                      const PluginBuildInfo& built, const PluginBuildInfo& ours, const char* kind,
                      VelocityLawPluginRecord& rec);

/// The declared parameters are the plug-in author's, checked before any is read (a name, once;
/// a known size kind; min <= max; a default within the range): a broken list is reported at
/// library_node as the plug-in's fault, not the scenario's.
void checkPluginParameterList(const io::YamlNode& library_node, const VelocityLawPluginRecord& rec,
                              const PluginParameter* parameters, int num_parameters);

/// The values of the declared parameters from owner's map `key` (checked against the names;
/// required when a parameter is), a per-component parameter with nv values.
PluginParameters readPluginParameters(const io::YamlNode& owner, const char* key,
                                      const PluginParameter* parameters, int num_parameters,
                                      int nv);

/// FNV-1a 64 of a file's bytes, as 16 lowercase hex digits; empty if the file cannot be read.
std::string fnv1a64File(const std::string& path);

}  // namespace aiauv::app
