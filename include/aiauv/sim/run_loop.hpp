#pragma once
// The run loop: integrates the closed loop from t0 to t_end, stopping exactly at every output
// sample, control sample (sampled-data mode) and control event, and records each output
// sample. Expected ends of a run are returned as a status, not thrown.
#include <atomic>
#include <functional>
#include <string>

#include "aiauv/sim/closed_loop.hpp"
#include "aiauv/sim/divergence_guard.hpp"
#include "aiauv/sim/integrator.hpp"
#include "aiauv/sim/recorder.hpp"

namespace aiauv {

struct RunSettings {
  double t0_s = 0.0;
  double duration_s = 10.0;
  double output_rate_hz = 100.0;
  bool sampled_control = false;
  double control_rate_hz = 1000.0;  ///< sampled-data mode only
  /// Reset the integrator at control events (RHS discontinuities). Needed by CVODE; harmless
  /// for RK4, which is restarted anyway.
  bool reset_at_events = true;
  /// Renormalise the base quaternion when its norm drifts by more than this.
  double quaternion_tolerance = 1e-9;
  /// Limits checked at every stop; the first violation ends the run `failed`.
  DivergenceLimits divergence;
};

enum class RunStatus { kCompleted, kFailed, kInterrupted };
const char* toString(RunStatus status);

struct RunResult {
  RunStatus status = RunStatus::kCompleted;
  std::string message;  ///< why it failed or stopped
  /// Failed by a programming error (an unexpected exception), not a numerical failure: the
  /// message says "internal error, please report" and where (exit code 70).
  bool internal_error = false;
  double end_time_s = 0.0;
  long samples = 0;
  double wall_time_s = 0.0;
  /// CPU time of the calling thread over the same span: unlike the wall time, it does not
  /// grow when other work shares the core (benchmarks and work-precision on a loaded machine).
  double cpu_time_s = 0.0;
};

/// Called after every output sample with (t, t_end); cheap calls, the callee throttles.
using ProgressCallback = std::function<void(double t, double t_end)>;

RunResult runClosedLoop(ClosedLoop& loop, Integrator& integrator, Recorder& recorder,
                        const PlantState& initial, const RunSettings& settings,
                        const std::atomic<bool>* interrupt = nullptr,
                        const ProgressCallback& progress = {});

}  // namespace aiauv
