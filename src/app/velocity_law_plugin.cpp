#include "app/velocity_law_plugin.hpp"

#include <algorithm>
#include <cstring>
#include <utility>
#include <vector>

#include "aiauv/control/velocity_law_plugin.hpp"
#include "aiauv/dynamics/forward_dynamics.hpp"
#include "aiauv/system/output_layout.hpp"
#include "app/plugin_library.hpp"

namespace aiauv::app {

namespace {

/// A failure of plug-in code during the run: a numerical failure of the run (status failed,
/// exit code 1), never an internal error of aiauv-sim.
class VelocityLawPluginError : public NumericalError {
 public:
  using NumericalError::NumericalError;
};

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
    guarded("initialState", [&] { law_->initialState(state); });
  }
  VelocityLawNeeds needs() const override { return traits_.needs; }
  double defaultRestoringScale() const override { return traits_.default_restoring_scale; }
  void evaluate(const VelocityLawInputs& in, const Eigen::Ref<const VecX>& state,
                Eigen::Ref<VecX> tau, Eigen::Ref<VecX> state_dot) const override {
    guarded("evaluate", [&] { law_->evaluate(in, state, tau, state_dot); });
  }
  std::vector<VelocityLawSignal> signals() const override { return traits_.signals; }
  void signalValue(int signal, const Eigen::Ref<const VecX>& state, VecX& out) const override {
    guarded("signalValue", [&] { law_->signalValue(signal, state, out); });
    const VelocityLawSignal& s = traits_.signals[static_cast<std::size_t>(signal)];
    if (out.size() != s.size)
      throw VelocityLawPluginError("velocity-law plug-in '" + plugin_ + "' gave " +
                                   std::to_string(out.size()) + " values for its signal " +
                                   s.path + ", which it declares with " +
                                   std::to_string(s.size));
  }

 private:
  /// Runs plug-in code; what it throws becomes a VelocityLawPluginError naming the plug-in and
  /// `where`.
  template <class Call>
  void guarded(const char* where, Call&& call) const {
    try {
      call();
    } catch (...) {
      throw VelocityLawPluginError("velocity-law plug-in '" + plugin_ + "' failed in " + where +
                                   ": " + currentExceptionText());
    }
  }

  std::shared_ptr<void> library_;
  std::unique_ptr<VelocityLaw> law_;
  std::string plugin_;
  PluginLawTraits traits_;
};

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
  const std::string prefix = outputPath(OutputGroup::kControl) + "/";  // a law's signals' group
  for (const VelocityLawSignal& s : t.signals) {
    if (s.path.rfind(prefix, 0) != 0 || s.path.size() <= prefix.size() || s.size <= 0 ||
        std::find(paths.begin(), paths.end(), s.path) != paths.end())
      at.fail("plug-in '" + plugin + "' declares the signal '" + s.path + "' of size " +
              std::to_string(s.size) + ": a law's signals are distinct datasets " + prefix +
              "NAME of at least one value");
    paths.push_back(s.path);
  }
  return t;
}

}  // namespace

LoadedVelocityLawPlugin loadVelocityLawPlugin(const io::YamlNode& controller, int nv) {
  const io::YamlNode library_node = controller.required("library");
  LoadedVelocityLawPlugin out;
  VelocityLawPluginRecord& rec = out.record;
  // A plug-in of version 1 exports its own entry point; its structs are a prefix of this
  // version's (velocity_law_plugin.hpp), so it is loaded as it is.
  const OpenedPluginLibrary lib = openPluginLibrary(library_node, AIAUV_VELOCITY_LAW_PLUGIN_SYMBOL,
                                                    "include/aiauv/control/velocity_law_plugin.hpp",
                                                    rec, AIAUV_VELOCITY_LAW_PLUGIN_SYMBOL_V1);
  const int version = std::strcmp(lib.symbol, AIAUV_VELOCITY_LAW_PLUGIN_SYMBOL_V1) == 0
                          ? kOldestVelocityLawPluginInterfaceVersion
                          : kVelocityLawPluginInterfaceVersion;
  const VelocityLawPlugin* plugin =
      callPluginEntry<VelocityLawPlugin>(library_node, lib, rec.library, lib.symbol);
  if (!plugin || !plugin->name || !plugin->create ||
      (plugin->num_parameters > 0 && !plugin->parameters) || plugin->num_parameters < 0)
    library_node.fail("plug-in library " + rec.library + ": " + lib.symbol +
                      " returned an incomplete description (name, create and parameters)");
  if (plugin->build.interface_version != version)
    library_node.fail("plug-in '" + std::string(plugin->name) + "' (" + rec.library +
                      ") implements velocity-law plug-in interface version " +
                      std::to_string(plugin->build.interface_version) +
                      "; this aiauv-sim implements " +
                      std::to_string(kVelocityLawPluginInterfaceVersion) + " and loads " +
                      std::to_string(kOldestVelocityLawPluginInterfaceVersion) + " through " +
                      AIAUV_VELOCITY_LAW_PLUGIN_SYMBOL_V1 + " (rebuild it against this SDK)");
  checkPluginBuild(library_node, plugin->name, plugin->build, AIAUV_PLUGIN_BUILD_INFO(version),
                   "velocity-law", rec);
  checkPluginParameterList(library_node, rec, plugin->parameters, plugin->num_parameters);

  // The gains against the declared parameters.
  PluginParameters values = readPluginParameters(controller, "gains", plugin->parameters,
                                                 plugin->num_parameters, nv);
  const std::optional<io::YamlNode> gains = controller.find("gains");
  const io::YamlNode& at = gains ? *gains : library_node;
  std::unique_ptr<VelocityLaw> law;
  try {
    law.reset(plugin->create(nv, values));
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
  out.law = std::make_shared<const PluginVelocityLaw>(lib.library, std::move(law), rec.name,
                                                      std::move(traits));
  return out;
}

}  // namespace aiauv::app
