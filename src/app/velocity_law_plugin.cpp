#include "app/velocity_law_plugin.hpp"

#include <utility>

#include "aiauv/control/velocity_law_plugin.hpp"
#include "aiauv/dynamics/forward_dynamics.hpp"
#include "app/plugin_library.hpp"

namespace aiauv::app {

namespace {

/// A failure of plug-in code during the run: a numerical failure of the run (status failed,
/// exit code 1), never an internal error of aiauv-sim.
class VelocityLawPluginError : public NumericalError {
 public:
  using NumericalError::NumericalError;
};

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

}  // namespace

LoadedVelocityLawPlugin loadVelocityLawPlugin(const io::YamlNode& controller, int nv) {
  const io::YamlNode library_node = controller.required("library");
  LoadedVelocityLawPlugin out;
  VelocityLawPluginRecord& rec = out.record;
  const OpenedPluginLibrary lib = openPluginLibrary(
      library_node, AIAUV_VELOCITY_LAW_PLUGIN_SYMBOL, "include/aiauv/control/velocity_law_plugin.hpp",
      rec);
  const VelocityLawPlugin* plugin = callPluginEntry<VelocityLawPlugin>(
      library_node, lib, rec.library, AIAUV_VELOCITY_LAW_PLUGIN_SYMBOL);
  if (!plugin || !plugin->name || !plugin->create ||
      (plugin->num_parameters > 0 && !plugin->parameters) || plugin->num_parameters < 0)
    library_node.fail("plug-in library " + rec.library + ": " + AIAUV_VELOCITY_LAW_PLUGIN_SYMBOL +
                      " returned an incomplete description (name, create and parameters)");
  checkPluginBuild(library_node, plugin->name, plugin->build, AIAUV_VELOCITY_LAW_PLUGIN_BUILD,
                   "velocity-law", rec);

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
  if (law->dim() != nv)
    at.fail("plug-in '" + rec.name + "' built a law of dimension " + std::to_string(law->dim()) +
            " for N = " + std::to_string(nv));
  if (law->numStates() < 0)
    at.fail("plug-in '" + rec.name + "' declares a negative number of states");
  out.law = std::make_shared<const PluginVelocityLaw>(lib.library, std::move(law), rec.name);
  return out;
}

}  // namespace aiauv::app
