#include "app/velocity_law_plugin.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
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

/// What a law says of itself, asked once at load (where a throw is an input error) and kept, so
/// that the run never calls plug-in code for it.
struct PluginLawTraits {
  std::string name;
  int dim = 0;
  int num_states = 0;
  VelocityLawNeeds needs;
  double default_restoring_scale = 0.0;
  std::vector<VelocityLawSignal> signals;
};

/// The plug-in's law, with the library it lives in: the law is destroyed before the library is
/// closed (members are destroyed in reverse order). Calls forward to the law; what it throws
/// becomes a VelocityLawPluginError naming the plug-in. The forwarding costs one more virtual
/// call per evaluation; the try blocks cost nothing unless something is thrown.
class PluginVelocityLaw final : public VelocityLaw {
 public:
  PluginVelocityLaw(std::shared_ptr<void> library, std::unique_ptr<VelocityLaw> law,
                    std::string plugin, PluginLawTraits traits)
      : library_(std::move(library)),
        law_(std::move(law)),
        plugin_(std::move(plugin)),
        traits_(std::move(traits)) {}

  const char* name() const override { return traits_.name.c_str(); }
  int dim() const override { return traits_.dim; }
  int numStates() const override { return traits_.num_states; }
  void initialState(Eigen::Ref<VecX> state) const override {
    try {
      law_->initialState(state);
    } catch (...) {
      fail("initialState");
    }
  }
  VelocityLawNeeds needs() const override { return traits_.needs; }
  double defaultRestoringScale() const override { return traits_.default_restoring_scale; }
  void evaluate(const VelocityLawInputs& in, const Eigen::Ref<const VecX>& state,
                Eigen::Ref<VecX> tau, Eigen::Ref<VecX> state_dot) const override {
    try {
      law_->evaluate(in, state, tau, state_dot);
    } catch (...) {
      fail("evaluate");
    }
  }
  std::vector<VelocityLawSignal> signals() const override { return traits_.signals; }
  void signalValue(int signal, const Eigen::Ref<const VecX>& state, VecX& out) const override {
    try {
      law_->signalValue(signal, state, out);
    } catch (...) {
      fail("signalValue");
    }
    const VelocityLawSignal& s = traits_.signals[static_cast<std::size_t>(signal)];
    if (out.size() != s.size)
      throw VelocityLawPluginError("velocity-law plug-in '" + plugin_ + "' gave " +
                                   std::to_string(out.size()) + " values for its signal " +
                                   s.path + ", which it declares with " +
                                   std::to_string(s.size));
  }

 private:
  [[noreturn]] void fail(const char* where) const {
    throw VelocityLawPluginError("velocity-law plug-in '" + plugin_ + "' failed in " + where +
                                 ": " + currentExceptionText());
  }

  std::shared_ptr<void> library_;
  std::unique_ptr<VelocityLaw> law_;
  std::string plugin_;
  PluginLawTraits traits_;
};

/// The declared parameters are the plug-in author's, checked before any is read: a broken list
/// is the plug-in's fault and said so, not the scenario's.
void checkParameterList(const VelocityLawPlugin& plugin, const std::string& library,
                        const io::YamlNode& at) {
  std::vector<std::string> seen;
  for (int i = 0; i < plugin.num_parameters; ++i) {
    const PluginParameter& p = plugin.parameters[i];
    const std::string which = "parameter " + std::to_string(i + 1) +
                              (p.name ? std::string(" '") + p.name + "'" : std::string());
    const auto bad = [&](const std::string& what) {
      at.fail("plug-in '" + std::string(plugin.name) + "' (" + library + ") declares its " +
              which + " " + what);
    };
    if (!p.name || !*p.name) bad("without a name");
    if (std::find(seen.begin(), seen.end(), p.name) != seen.end()) bad("twice");
    seen.emplace_back(p.name);
    if (p.size != PluginParameterSize::kScalar && p.size != PluginParameterSize::kPerComponent)
      bad("with an unknown size kind " + std::to_string(static_cast<int>(p.size)));
    if (!(p.min <= p.max)) bad("with an empty range [min, max]");
    if (!p.required && !(std::isfinite(p.default_value) && p.default_value >= p.min &&
                         p.default_value <= p.max))
      bad("with a default outside its range");
  }
}

/// Asks the law what it is, once; a throw or an unusable signal is an input error of the plug-in.
PluginLawTraits lawTraits(const VelocityLaw& law, const std::string& plugin,
                          const io::YamlNode& at) {
  PluginLawTraits t;
  try {
    t.name = law.name() ? law.name() : "";
    t.dim = law.dim();
    t.num_states = law.numStates();
    t.needs = law.needs();
    t.default_restoring_scale = law.defaultRestoringScale();
    t.signals = law.signals();
  } catch (...) {
    at.fail("plug-in '" + plugin + "' failed to describe its law: " + currentExceptionText());
  }
  std::vector<std::string> paths;
  for (const VelocityLawSignal& s : t.signals) {
    if (s.path.rfind("/control/", 0) != 0 || s.path.size() <= 9 || s.size <= 0 ||
        std::find(paths.begin(), paths.end(), s.path) != paths.end())
      at.fail("plug-in '" + plugin + "' declares the signal '" + s.path + "' of size " +
              std::to_string(s.size) +
              ": a law's signals are distinct datasets /control/NAME of at least one value");
    paths.push_back(s.path);
  }
  return t;
}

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
  checkParameterList(*plugin, rec.library, library_node);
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
  PluginLawTraits traits = lawTraits(*law, rec.name, at);
  if (traits.dim != nv)
    at.fail("plug-in '" + rec.name + "' built a law of dimension " + std::to_string(traits.dim) +
            " for N = " + std::to_string(nv));
  if (traits.num_states < 0)
    at.fail("plug-in '" + rec.name + "' declares a negative number of states");
  out.law = std::make_shared<const PluginVelocityLaw>(std::move(library), std::move(law), rec.name,
                                                      std::move(traits));
  return out;
}

}  // namespace aiauv::app
