#pragma once
// Studies (docs/sweeps.md): a base scenario and axes of values, expanded into numbered cases,
// each a self-contained, validated scenario. Grid axes (lists, linear and log ranges, zipped
// groups) form a Cartesian product; random axes draw from uniform, normal or log-normal
// distributions, `samples` draws per grid point. A draw is a pure function of (seed, the case's
// sample number, the key path), by a counter-based generator (splitmix64), so that a case gets
// the same value whatever the number of workers and whether it runs alone.
//
//   const Study study = loadStudy("scenarios/studies/smc_gain_grid.yaml");
//   const StudyPlan plan = planStudy(study, "results/smc_gain_grid");  // writes the case files
#include <atomic>
#include <memory>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/app/scenario_runner.hpp"

namespace aiauv {

/// Where an axis on a model parameter goes: the plant's robot, the controller's model or both.
enum class StudyTarget { kScenario, kPlant, kController, kBoth };
enum class Distribution { kNone, kUniform, kNormal, kLognormal };

/// One key of an axis (a zip group has several keys sharing one index).
struct StudyAxisKey {
  std::string key;  ///< as written; robot-relative when target is a model; may hold "[*]"
  StudyTarget target = StudyTarget::kScenario;
  bool relative = false;  ///< value = nominal * (1 + x)
  /// Random axis over [*]: one draw per sample for every element (keyed by the pattern, not by
  /// the concrete path), so that every element gets the same x.
  bool common = false;
  /// On links[...].mass_kg: the link's displaced volume is held at its nominal value (explicit
  /// or derived, mass / density), so a mass change is a weight change of dm g.
  bool fixed_volume = false;
  std::vector<std::string> values;  ///< grid values, YAML text (empty for a random axis)
  Distribution distribution = Distribution::kNone;
  double p1 = 0.0, p2 = 0.0;  ///< uniform: low, high; normal: mean, std; lognormal: mu, sigma
  int line = 0;               ///< in the study file
};

/// A grid dimension (one key, or a zip group) or a random axis (one key).
struct StudyAxis {
  std::vector<StudyAxisKey> keys;
  bool random() const { return keys.front().distribution != Distribution::kNone; }
  std::size_t size() const { return keys.front().values.size(); }
};

struct Study {
  std::string name;
  std::string file;           ///< the study file as given
  std::string scenario_path;  ///< the base scenario (relative paths: from the study's directory)
  std::vector<ScenarioOverride> fixed;  ///< `set:`, applied to every case first
  std::vector<StudyAxis> axes;
  int samples = 1;  ///< random draws per grid point
  std::uint64_t seed = 0;
};

/// Reads and checks a study file (strict YAML; errors name the file, key path and line).
Study loadStudy(const std::string& path);

/// A draw of U[0, 1) for (seed, sample, key, stream): splitmix64 of a counter, no state.
double studyUniform(std::uint64_t seed, std::uint64_t sample, const std::string& key,
                    std::uint64_t stream = 0);
/// x of the axis key's distribution for one sample (Box-Muller on two uniforms for normals).
double studyDraw(const StudyAxisKey& axis, std::uint64_t seed, std::uint64_t sample,
                 const std::string& concrete_key);

/// One value of a case in the manifest: the scenario key it sets and the value shown.
struct StudyValue {
  std::string key;    ///< full scenario key path ("robot.links[2].length_m")
  std::string shown;  ///< as in the study (a file reference stays a name)
  std::string factor;  ///< relative axes: 1 + x, the factor on the nominal; empty otherwise
};

/// The manifest's column of a value's factor (beside its "set:KEY" column).
std::string factorColumnName(const std::string& key_path);

struct StudyCase {
  int number = 0;       ///< 1-based
  std::string name;     ///< "case_0001"
  int sample = 0;       ///< Monte Carlo sample number (0 without random axes)
  /// The case's values as its resolved scenario holds them (read back after the overrides are
  /// applied, so the manifest states what ran).
  std::vector<StudyValue> values;
};

/// Number of cases: the product of the grid sizes, times samples (saturating at SIZE_MAX).
std::size_t studyCaseCount(const Study& study);

/// The largest study planStudy expands.
constexpr std::size_t kMaxStudyCases = 1000000;

/// Planning stopped by a signal (the stop flag of planStudy); nothing new is left on disk.
struct StudyInterrupted : std::runtime_error {
  explicit StudyInterrupted(int signo)
      : std::runtime_error("interrupted by signal " + std::to_string(signo)), signal(signo) {}
  int signal;
};

/// The planned study on disk: DIR/base.yaml (the base scenario with every file reference
/// inlined, and the controller's model pinned to the nominal robot when an axis changes only
/// one of them), DIR/cases/case_NNNN.yaml (resolved and validated), DIR/jobs.txt and the
/// manifest's columns. Output files are DIR/runs/case_NNNN.h5, logs DIR/logs/case_NNNN.log.
struct PlannedCase {
  StudyCase spec;
  std::string scenario_file, output_file, log_file;  ///< absolute
  long expected_samples = 0;  ///< output samples of a completed run (resume checks the output)
};
/// The lock of a study directory: flock(2) on DIR/.lock, which holds the pid of the sweep that
/// has it. One sweep (or plan) works in a directory at a time; a second is refused (StudyLocked)
/// instead of running the same cases beside the first. The descriptor is inherited by the
/// workers on purpose: the lock holds until the last process of the sweep has ended, also
/// when the sweep itself was killed.
class StudyDirLock {
 public:
  explicit StudyDirLock(const std::string& dir);
  ~StudyDirLock();
  StudyDirLock(const StudyDirLock&) = delete;
  StudyDirLock& operator=(const StudyDirLock&) = delete;

 private:
  int fd_ = -1;
};

/// Another process holds the study directory's lock (exit code 4, as for a directory that
/// cannot be written).
class StudyLocked : public OutputError {
 public:
  using OutputError::OutputError;
};

struct StudyPlan {
  std::string dir;  ///< absolute
  std::shared_ptr<StudyDirLock> lock;  ///< held from planning to the end of the sweep
  std::string name;
  std::vector<std::string> value_columns;  ///< the union of the cases' value keys, in order
  std::vector<std::string> factor_columns;  ///< the value keys with a factor (relative axes)
  std::vector<PlannedCase> cases;
};

/// Expands and writes the plan, case by case (each validated, written, then kept as its small
/// manifest record only). Overrides are applied a section before the keys inside it; nominal
/// values of relative axes and the lists of [*] come from the case's own scenario. A case
/// whose file changed since an earlier plan of DIR loses its stale output and log (resume never
/// mixes studies). Throws InputError for a bad study or a case that is not a valid scenario
/// (naming the case and the override), OutputError when DIR cannot be written,
/// StudyInterrupted when *stop_signal becomes non-zero; a directory it created is removed
/// again in each case. `executable` is written into jobs.txt.
StudyPlan planStudy(const Study& study, const std::string& dir, const std::string& executable,
                    const std::atomic<int>* stop_signal = nullptr);

/// The job list line of a case: `EXE run CASE.yaml -o OUT.h5 -q --label case_NNNN`.
std::vector<std::string> caseCommand(const PlannedCase& c, const std::string& executable);

}  // namespace aiauv
