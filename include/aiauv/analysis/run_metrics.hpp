#pragma once
// Performance metrics of one run file (docs/output.md), for `aiauv-sim summary` and scripts that
// compare controllers: per task set-point segments with IAE, settling time and steady-state
// error, and run-level actuator metrics (peak thrust, saturation, effort, total variation,
// allocation gap, final adaptive gains). Every definition is in docs/cli.md ("summary").
//
//   const Hdf5Reader file("run.h5");
//   const RunMetrics m = computeRunMetrics(file, MetricsOptions{});
//   std::cout << toMarkdown({m}, false);  // analysis/summary_table.hpp
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "aiauv/io/hdf5_reader.hpp"

namespace aiauv {

struct MetricsOptions {
  double settle_band = 0.02;       ///< settling band relative to the set-point step size
  double settle_floor_m = 1e-3;    ///< absolute floor of the band for position groups (m)
  double settle_floor_rad = 1e-3;  ///< absolute floor of the band for angle groups (rad)
  double steady_window_s = 5.0;    ///< steady-state window: the last min(this, 10 %) of a segment
  double steady_window_fraction = 0.1;
  /// Segments shorter than this (s) are listed but left out of max_steady_error and
  /// max_settling_s: e.g. the one-sample segment of a run ending on a set-point time.
  double min_segment_s = 1.0;
};

constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

/// sigma_min(T) above which the thrusts through the exact T+ (/actuators/thrust_required) are a
/// meaningful feasibility test (N/N, N m/N). At and below it T is singular or nearly so (the
/// straight Eelume cannot roll: sigma_min = 0) and a small roll moment "needs" unbounded thrust.
/// The same threshold as WELL_CONDITIONED in scripts/paper_claims.py.
constexpr double kWellConditionedSigmaMin = 0.01;

/// One maximal interval over which a task's raw set-point is constant.
struct SegmentMetrics {
  double start_s = kNoValue;       ///< time of its first sample
  double end_s = kNoValue;         ///< first sample of the next segment, or the last sample
  double step = kNoValue;          ///< ||set-point step|| of the group (first: from the value)
  double band = kNoValue;          ///< settling band
  double iae = kNoValue;           ///< integral of ||tracking error||_2 over the segment
  double settling_s = kNoValue;    ///< from start_s; NaN if never inside the band for good
  double steady_error = kNoValue;  ///< mean ||set-point error||_2 over the end window
  bool short_segment = false;      ///< shorter than MetricsOptions::min_segment_s: not in maxima
};

/// A task's components of one kind: positions (m) or angles (rad). A task of one kind is one
/// group named like the task; a pose task gives "<task>.position" and "<task>.orientation".
struct TaskGroupMetrics {
  std::string name;
  std::string unit;                    ///< "m", "rad" or "m, rad" (kind unknown)
  std::vector<int> columns;            ///< columns of the task's datasets in this group
  double iae = kNoValue;               ///< over the whole run
  double peak_error = kNoValue;        ///< max_t ||tracking error||_2
  double final_error = kNoValue;       ///< ||tracking error||_2 at the last sample
  double max_steady_error = kNoValue;  ///< max over segments
  double max_settling_s = kNoValue;    ///< max over segments (NaN if any never settled)
  std::vector<SegmentMetrics> segments;
};

struct RunMetrics {
  std::string file, run;  ///< path as given, its stem
  std::string robot, controller, actuation, scenario, status, status_message;
  /// The displayed name (the `run_name` attribute: --label, or the scenario's name with the
  /// controller an override chose); the scenario's name in files written before it.
  std::string run_name;
  double end_time_s = kNoValue, duration_s = kNoValue;
  std::int64_t samples = 0;
  /// The run's `--set` overrides (/provenance/overrides), key path and value, in order.
  std::vector<std::pair<std::string, std::string>> overrides;
  std::string note;  ///< why metrics are missing (e.g. a single sample); empty otherwise
  std::vector<TaskGroupMetrics> groups;
  /// Over the task groups: the IAEs of the position (m) and of the angle (rad) groups added
  /// up, the largest final error of each kind, and the longest settling time (NaN if a group
  /// did not settle). NaN where the run has no group of the kind.
  double iae_m_s = kNoValue, iae_rad_s = kNoValue;
  double final_error_m = kNoValue, final_error_rad = kNoValue;
  double max_settling_s = kNoValue;

  bool has_forces = false;  ///< false for kinematic-only and open-loop-free files
  double peak_thrust_n = kNoValue, thrust_limit_n = kNoValue;
  std::string peak_thruster;
  double peak_thrust_ratio = kNoValue;  ///< max_i max_t |f_i| / limit_i
  double thrust_saturation_s = kNoValue, joint_saturation_s = kNoValue;
  double saturation_fraction = kNoValue;  ///< thrust_saturation_s / recorded time span
  double thrust_effort = kNoValue, joint_effort = kNoValue;    ///< integral of sum u_i^2
  double thrust_tv = kNoValue, joint_tv = kNoValue;            ///< sum_k ||u_{k+1} - u_k||_1
  double thrust_tv_rate = kNoValue, joint_tv_rate = kNoValue;  ///< per second
  double peak_joint_torque_nm = kNoValue;
  double alloc_gap_max = kNoValue, alloc_gap_time_s = kNoValue, alloc_gap_rms = kNoValue;
  double k1_final_max = kNoValue, k1_final_mean = kNoValue;  ///< GSTA only
  /// Feasibility (/actuators/thrust_required, /actuators/allocation_sigma_min), for ideal
  /// actuation only (with allocation the applied thrusts are the measure) and over the samples
  /// where sigma_min(T) > kWellConditionedSigmaMin: the largest thrust the commanded body
  /// wrench needs through the exact T+ and the time any of them exceeds its limit; NaN when no
  /// sample qualifies. In every mode: the time T is well conditioned and the smallest
  /// sigma_min(T) of the run.
  double peak_thrust_required_n = kNoValue, infeasible_s = kNoValue;
  double well_conditioned_s = kNoValue, sigma_min_min = kNoValue;
};

/// Metrics of one file. Throws Hdf5Error for a file that is not a run output (no /time).
RunMetrics computeRunMetrics(const Hdf5Reader& file, const MetricsOptions& options);

// ---- building blocks (exposed for the tests) ---------------------------------------------------
/// Trapezoidal integral of y over t.
double trapezoid(const std::vector<double>& t, const std::vector<double>& y);
/// First index of each maximal run of identical rows of a row-major N x m array.
std::vector<std::int64_t> constantSegments(const std::vector<double>& rows, std::int64_t m);
/// Time from t[first] after which y <= band up to t[last] (linear interpolation of the last
/// crossing); NaN if y[last] > band.
double settlingTime(const std::vector<double>& t, const std::vector<double>& y, std::size_t first,
                    std::size_t last, double band);
/// Total variation sum_k ||u_{k+1} - u_k||_1 of a row-major N x m array.
double totalVariation(const std::vector<double>& rows, std::int64_t m);
/// Time during which any of the columns [begin, end) of the N x m indicator array is set, each
/// sample holding until the next (zero-order hold).
double heldTime(const std::vector<double>& t, const std::vector<double>& flags, std::int64_t m,
                std::int64_t begin, std::int64_t end);

}  // namespace aiauv
