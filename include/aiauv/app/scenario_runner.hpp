#pragma once
// Runs a loaded scenario end to end: builds the control system and integrator, streams the
// HDF5 output under a temporary name, writes provenance and status, and moves the file to its
// final path. A failed or interrupted run still produces its file (status says so).
#include <atomic>
#include <string>
#include <vector>

#include "aiauv/sim/run_loop.hpp"
#include "aiauv/app/scenario.hpp"
#include "aiauv/app/scenario_loader.hpp"

namespace aiauv {

/// The output file could not be created or written (exit code 4).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunOptions {
  std::string output_path;   ///< overrides scenario.output.path when non-empty
  std::string command_line;  ///< stored as provenance
  /// The `--set` overrides as given ("key.path=value"), stored as /provenance/overrides so that
  /// `summary` can show the swept values (docs/output.md).
  std::vector<std::string> overrides;
  /// The run's displayed name, stored as the `run_name` attribute (docs/output.md); empty =
  /// the scenario's name.
  std::string run_name;
  const std::atomic<bool>* interrupt = nullptr;
  /// The signal that raised `interrupt` (0 = none), stored as `interrupt_signal`.
  const std::atomic<int>* interrupt_signal = nullptr;
  ProgressCallback progress;
};

/// The name a run is shown by (progress lines, the `run_name` attribute, summary tables, figure
/// titles) when overrides chose its controller: `name` with "[controller=C]", e.g.
/// "fig2_smc_fast [controller=gsta]" (C: a file reference's stem, else `type_name`, the
/// controller's type, for an inline map or a `controller.type` override); `name` when no
/// override touches the controller. `run --set` and a study's axes both name runs by it.
std::string nameWithControllerOverride(const std::string& name,
                                       const std::vector<ScenarioOverride>& overrides,
                                       const std::string& type_name);

struct ScenarioRunResult {
  RunResult run;
  std::string output_path;
  IntegratorStats stats;
  std::string integrator;
};

/// Checks, before any work, that the run can write `path`: not a directory, not a device or
/// FIFO, not any input file of the scenario (same device and inode), its directory writable
/// (created if missing). Throws OutputError (exit code 4) otherwise.
void prepareOutputPath(const Scenario& scenario, const std::string& path);

/// Runs the scenario; the output path is checked first (prepareOutputPath).
ScenarioRunResult runScenario(const Scenario& scenario, const RunOptions& options);

}  // namespace aiauv
