#include "app/velocity_law_plugin.hpp"

#include <dlfcn.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <utility>
#include <vector>

#include "aiauv/control/velocity_law_plugin.hpp"
#include "aiauv/dynamics/forward_dynamics.hpp"
#include "io/input_file.hpp"

namespace aiauv::app {
namespace fs = std::filesystem;

namespace {

/// A failure of plug-in code during the run: a numerical failure of the run (status failed,
/// exit code 1), never an internal error of aiauv-sim.
class VelocityLawPluginError : public NumericalError {
 public:
  using NumericalError::NumericalError;
};

std::string currentExceptionText() {
  try {
    throw;
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "an exception that is not a std::exception";
  }
}

/// The plug-in's law, with the library it lives in: the law is destroyed before the library is
/// closed (members are destroyed in reverse order). Calls forward to the law; what it throws
/// becomes a VelocityLawPluginError naming the plug-in. The forwarding costs one more virtual
/// call per evaluation; the try blocks cost nothing unless something is thrown.
class PluginVelocityLaw final : public VelocityLaw {
 public:
  PluginVelocityLaw(std::shared_ptr<void> library, std::unique_ptr<VelocityLaw> law,
                    std::string plugin)
      : library_(std::move(library)), law_(std::move(law)), plugin_(std::move(plugin)) {}

  const char* name() const override { return law_->name(); }
  int dim() const override { return law_->dim(); }
  int numStates() const override { return law_->numStates(); }
  void initialState(Eigen::Ref<VecX> state) const override {
    try {
      law_->initialState(state);
    } catch (...) {
      fail("initialState");
    }
  }
  VelocityLawNeeds needs() const override { return law_->needs(); }
  double defaultRestoringScale() const override { return law_->defaultRestoringScale(); }
  void evaluate(const VelocityLawInputs& in, const Eigen::Ref<const VecX>& state,
                Eigen::Ref<VecX> tau, Eigen::Ref<VecX> state_dot) const override {
    try {
      law_->evaluate(in, state, tau, state_dot);
    } catch (...) {
      fail("evaluate");
    }
  }
  std::vector<VelocityLawSignal> signals() const override { return law_->signals(); }
  void signalValue(int signal, const Eigen::Ref<const VecX>& state, VecX& out) const override {
    try {
      law_->signalValue(signal, state, out);
    } catch (...) {
      fail("signalValue");
    }
  }

 private:
  [[noreturn]] void fail(const char* where) const {
    throw VelocityLawPluginError("velocity-law plug-in '" + plugin_ + "' failed in " + where +
                                 ": " + currentExceptionText());
  }

  std::shared_ptr<void> library_;
  std::unique_ptr<VelocityLaw> law_;
  std::string plugin_;
};

std::string buildText(const PluginBuildInfo& b) {
  std::ostringstream out;
  out << (b.compiler_id == 1 ? "GCC " : b.compiler_id == 2 ? "Clang " : "compiler ")
      << b.compiler_major << ", libstdc++ cxx11 ABI " << b.cxx11_abi << ", Eigen "
      << b.eigen_version / 10000 << "." << b.eigen_version / 100 % 100 << "."
      << b.eigen_version % 100;
  return out.str();
}

/// The library's path: absolute as is, relative to the directory of the file holding the key.
std::string resolveLibrary(const io::YamlNode& node) {
  const std::string ref = node.asNonEmptyString();
  fs::path path(ref);
  if (path.is_relative()) path = fs::path(node.file()).parent_path() / path;
  std::error_code ec;
  const std::string abs = fs::absolute(path, ec).lexically_normal().string();
  if (!io::entryExists(abs))
    node.fail("plug-in library '" + ref + "' not found (searched: " + abs + ")");
  if (!fs::is_regular_file(abs, ec))
    node.fail("plug-in library '" + ref + "' is not a regular file: " + abs);
  return abs;
}

std::string valueCountText(int nv) {
  return std::to_string(nv) + " values (6 + n = 6 + " + std::to_string(nv - 6) + ")";
}

/// The values of one declared parameter, from its node (or its default).
VecX readParameter(const PluginParameter& p, const std::optional<io::YamlNode>& node, int nv) {
  const int size = p.size == PluginParameterSize::kPerComponent ? nv : 1;
  if (!node) return VecX::Constant(size, p.default_value);
  if (node->isSequence()) {
    if (p.size == PluginParameterSize::kScalar)
      node->fail("expected one number, got " + node->describe());
    if (static_cast<int>(node->size()) != nv)
      node->fail("expected a number or " + valueCountText(nv) + ", got " + node->describe());
    VecX out(nv);
    for (int i = 0; i < nv; ++i)
      out[i] = node->at(static_cast<size_t>(i)).asDoubleInRange(p.min, p.max);
    return out;
  }
  return VecX::Constant(size, node->asDoubleInRange(p.min, p.max));
}

}  // namespace

std::string fnv1a64File(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a 64 offset basis
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buffer[i]);
      h *= 0x100000001b3ULL;  // FNV-1a 64 prime
    }
    if (in.eof()) break;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

LoadedVelocityLawPlugin loadVelocityLawPlugin(const io::YamlNode& controller, int nv) {
  const io::YamlNode library_node = controller.required("library");
  LoadedVelocityLawPlugin out;
  VelocityLawPluginRecord& rec = out.record;
  rec.reference = library_node.asNonEmptyString();
  rec.library = resolveLibrary(library_node);

  // RTLD_NOW: an unresolved symbol is an error here, not a crash during the run. RTLD_LOCAL:
  // the plug-in's symbols stay its own.
  ::dlerror();
  void* handle = ::dlopen(rec.library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = ::dlerror();
    library_node.fail("cannot load plug-in library " + rec.library + ": " +
                      (why ? why : "unknown dlopen error"));
  }
  std::shared_ptr<void> library(handle, [](void* h) { ::dlclose(h); });
  ::dlerror();
  void* symbol = ::dlsym(handle, AIAUV_VELOCITY_LAW_PLUGIN_SYMBOL);
  if (!symbol)
    library_node.fail("plug-in library " + rec.library + " does not export " +
                      AIAUV_VELOCITY_LAW_PLUGIN_SYMBOL +
                      " (extern \"C\", include/aiauv/control/velocity_law_plugin.hpp)");
  const auto entry = reinterpret_cast<AiauvVelocityLawPluginEntry>(symbol);
  const VelocityLawPlugin* plugin = nullptr;
  try {
    plugin = entry();
  } catch (...) {
    library_node.fail("plug-in library " + rec.library + ": " + AIAUV_VELOCITY_LAW_PLUGIN_SYMBOL +
                      " threw: " + currentExceptionText());
  }
  if (!plugin || !plugin->name || !plugin->create ||
      (plugin->num_parameters > 0 && !plugin->parameters) || plugin->num_parameters < 0)
    library_node.fail("plug-in library " + rec.library + ": " + AIAUV_VELOCITY_LAW_PLUGIN_SYMBOL +
                      " returned an incomplete description (name, create and parameters)");
  const PluginBuildInfo& built = plugin->build;
  if (built.interface_version != kVelocityLawPluginInterfaceVersion)
    library_node.fail("plug-in '" + std::string(plugin->name) + "' (" + rec.library +
                      ") implements velocity-law plug-in interface version " +
                      std::to_string(built.interface_version) + "; this aiauv-sim implements " +
                      std::to_string(kVelocityLawPluginInterfaceVersion) +
                      " (rebuild it against this SDK)");
  const PluginBuildInfo ours = AIAUV_VELOCITY_LAW_PLUGIN_BUILD;
  if (built.compiler_id != ours.compiler_id || built.compiler_major != ours.compiler_major ||
      built.cxx11_abi != ours.cxx11_abi || built.eigen_version != ours.eigen_version)
    library_node.fail("plug-in '" + std::string(plugin->name) + "' (" + rec.library +
                      ") was built with " + buildText(built) + "; this aiauv-sim with " +
                      buildText(ours) + " (the interface is C++: rebuild it with the same)");
  rec.name = plugin->name;
  rec.interface_version = built.interface_version;
  rec.compiler = built.compiler ? built.compiler : "";
  rec.fnv1a64 = fnv1a64File(rec.library);

  // The gains against the declared parameters.
  std::vector<std::string> names;
  for (int i = 0; i < plugin->num_parameters; ++i)
    names.push_back(plugin->parameters[i].name);
  const std::optional<io::YamlNode> gains = controller.find("gains");
  bool any_required = false;
  for (int i = 0; i < plugin->num_parameters; ++i)
    any_required = any_required || plugin->parameters[i].required;
  if (!gains && any_required) controller.required("gains");
  if (gains) gains->checkKeys(names);
  std::vector<std::pair<std::string, VecX>> values;
  for (int i = 0; i < plugin->num_parameters; ++i) {
    const PluginParameter& p = plugin->parameters[i];
    std::optional<io::YamlNode> node = gains ? gains->find(p.name) : std::nullopt;
    if (!node && p.required) gains->required(p.name);
    values.emplace_back(p.name, readParameter(p, node, nv));
  }
  const io::YamlNode& at = gains ? *gains : library_node;
  std::unique_ptr<VelocityLaw> law;
  try {
    law.reset(plugin->create(nv, PluginParameters(nv, std::move(values))));
  } catch (...) {
    at.fail("plug-in '" + rec.name + "' refused its parameters: " + currentExceptionText());
  }
  if (!law) at.fail("plug-in '" + rec.name + "' built no law (create returned null)");
  if (law->dim() != nv)
    at.fail("plug-in '" + rec.name + "' built a law of dimension " + std::to_string(law->dim()) +
            " for N = " + std::to_string(nv));
  if (law->numStates() < 0)
    at.fail("plug-in '" + rec.name + "' declares a negative number of states");
  out.law = std::make_shared<const PluginVelocityLaw>(std::move(library), std::move(law), rec.name);
  return out;
}

}  // namespace aiauv::app
