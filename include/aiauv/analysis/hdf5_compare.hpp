#pragma once
// Dataset-by-dataset comparison of two HDF5 files (`aiauv-sim compare`, docs/cli.md): the
// regression check of CI and users, a fresh run against a reference file. B is the reference:
// an element passes when |a - b| <= atol + rtol * |b|, so both tolerances act at once (atol
// for values near zero, rtol for large ones). Only datasets are compared, never attributes:
// wall time, creation time and the command line are attributes and differ between any two runs.
//
//   CompareOptions options;
//   options.datasets = {"/base/position", "/tasks"};
//   const CompareResult r = compareFiles("fresh.h5", "tests/data/reference.h5", options);
//   if (!r.ok()) ...  // r.datasets holds one DatasetComparison per dataset, sorted by path
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "aiauv/system/output_layout.hpp"

namespace aiauv {

struct CompareOptions {
  double rtol = 1e-9;   ///< relative tolerance, scaled by |b| (the reference value)
  double atol = 1e-12;  ///< absolute tolerance
  /// Dataset paths or group prefixes to compare ("/tasks" covers "/tasks/x/value" but not
  /// "/tasks2"); empty: every dataset of either file. An entry matching no dataset in either
  /// file is a difference (status kMissing).
  std::vector<std::string> datasets;
  /// Prefixes left out. /provenance holds the robot file texts, which legitimately differ
  /// when only a comment changed. When an include and an exclude prefix both match a
  /// dataset, the longer (more specific) one decides: --datasets /provenance/robot_file wins.
  std::vector<std::string> exclude{outputPath(OutputGroup::kProvenance)};
};

enum class CompareStatus {
  kOk,       ///< every element within tolerance (strings: all equal)
  kDiff,     ///< same shape, some element outside tolerance (strings: some differ)
  kMissing,  ///< in one file only, or a requested path matching nothing
  kShape,    ///< different shapes (time series of runs of different duration land here)
  kType,     ///< numbers in one file, strings in the other
  kSkipped,  ///< neither numbers nor strings (compound, opaque, ...): not comparable, no verdict
};

/// "ok", "DIFF", "missing", "shape", "type", "skipped": the words of the text report.
const char* toString(CompareStatus status);

/// The verdict for one dataset (or, for kMissing from --datasets, one requested path).
struct DatasetComparison {
  std::string path;
  CompareStatus status = CompareStatus::kOk;
  bool in_a = false, in_b = false;
  bool is_string = false;
  std::vector<std::int64_t> shape_a, shape_b;  ///< empty for a scalar or a missing dataset
  std::string message;                         ///< why, for kMissing, kShape, kType, kSkipped

  std::int64_t elements = 0;  ///< compared elements (the common size)
  std::int64_t failing = 0;   ///< elements outside tolerance (strings: unequal)
  /// Over all elements; infinite when a NaN or Inf does not match its counterpart.
  double max_abs_diff = 0.0;
  /// |a - b| / |b|; infinite where b = 0 and a != 0.
  double max_rel_diff = 0.0;

  /// The worst element: the largest |a - b| / (atol + rtol |b|) (the first of equals; for
  /// strings the first unequal one). Set when some element differs at all.
  bool has_worst = false;
  std::vector<std::int64_t> worst_index;  ///< one index per dimension, row-major
  double worst_a = 0.0, worst_b = 0.0;
  std::string worst_string_a, worst_string_b;
  /// The worst element's column by name, for a task dataset (N x m_i under /tasks/<name>) whose
  /// group names its components (attribute component_names, the reference's or else A's).
  std::string worst_component;
  /// /time at the worst row, when the first dimension has /time's length (reference's /time).
  bool has_worst_time = false;
  double worst_time = 0.0;

  bool passed() const { return status == CompareStatus::kOk || status == CompareStatus::kSkipped; }
};

struct CompareResult {
  std::string path_a, path_b;
  std::vector<DatasetComparison> datasets;  ///< sorted by path

  /// Number of entries that did not pass.
  int differing() const;
  bool ok() const { return differing() == 0; }
};

/// A file that is missing, not HDF5 or not readable: the CLI exits with code 2 on this.
class CompareInputError : public std::runtime_error {
 public:
  CompareInputError(std::string file, std::string reason);
  const std::string& file() const { return file_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_, reason_;
};

/// Compares the selected datasets of A against the reference B. Throws CompareInputError
/// when a file cannot be opened or read, std::invalid_argument for a negative or non-finite
/// tolerance. Differences are results, never exceptions.
CompareResult compareFiles(const std::string& path_a, const std::string& path_b,
                           const CompareOptions& options = {});

}  // namespace aiauv
