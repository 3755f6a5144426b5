#include "aiauv/analysis/hdf5_compare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "aiauv/io/hdf5_reader.hpp"
#include "aiauv/system/output_layout.hpp"

namespace aiauv {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// "tasks/" -> "/tasks", "/" stays "/": prefixes as the reader's absolute dataset paths.
std::string normalisePrefix(const std::string& prefix) {
  std::string out;
  for (char c : prefix) {
    if (c == '/' && !out.empty() && out.back() == '/') continue;  // "//" -> "/"
    out += c;
  }
  if (out.empty() || out.front() != '/') out.insert(out.begin(), '/');
  while (out.size() > 1 && out.back() == '/')
    out.pop_back();
  return out;
}

/// Whole path components only: "/tasks" matches "/tasks/a/value", not "/tasks2".
bool prefixMatches(const std::string& prefix, const std::string& path) {
  if (prefix == "/") return true;
  if (path.compare(0, prefix.size(), prefix) != 0) return false;
  return path.size() == prefix.size() || path[prefix.size()] == '/';
}

/// The include and exclude prefixes; the longest matching one decides, includes win ties.
class Selection {
 public:
  explicit Selection(const CompareOptions& options) {
    for (const std::string& d : options.datasets)
      includes_.push_back(normalisePrefix(d));
    for (const std::string& e : options.exclude)
      excludes_.push_back(normalisePrefix(e));
  }

  const std::vector<std::string>& includes() const { return includes_; }

  bool selects(const std::string& path) const {
    // With no --datasets everything is included, at a length below any explicit prefix.
    long include_len = includes_.empty() ? 0 : -1;
    for (const std::string& d : includes_)
      if (prefixMatches(d, path)) include_len = std::max(include_len, long(d.size()));
    if (include_len < 0) return false;
    for (const std::string& e : excludes_)
      if (prefixMatches(e, path) && long(e.size()) > include_len) return false;
    return true;
  }

 private:
  std::vector<std::string> includes_, excludes_;
};

/// "HDF5: file.h5: /x: cannot read" -> "/x: cannot read": the file is named separately.
std::string reasonWithoutFile(const std::string& message, const std::string& file) {
  const std::string prefix = "HDF5: " + file + ": ";
  if (message.compare(0, prefix.size(), prefix) == 0) return message.substr(prefix.size());
  return message;
}

/// Runs a read on one file's reader, turning its Hdf5Error into a CompareInputError that
/// names that file, so the caller knows which input is unreadable.
template <typename Read>
auto guarded(const std::string& file, Read read) -> decltype(read()) {
  try {
    return read();
  } catch (const Hdf5Error& e) {
    throw CompareInputError(file, reasonWithoutFile(e.what(), file));
  }
}

std::vector<std::int64_t> unravel(std::int64_t flat, const std::vector<std::int64_t>& shape) {
  std::vector<std::int64_t> index(shape.size(), 0);
  for (size_t i = shape.size(); i-- > 0;) {
    index[i] = flat % shape[i];
    flat /= shape[i];
  }
  return index;
}

std::string shapeText(const std::vector<std::int64_t>& shape) {
  if (shape.empty()) return "scalar";
  std::string out;
  for (size_t i = 0; i < shape.size(); ++i)
    out += (i ? " x " : "") + std::to_string(shape[i]);
  return out;
}

/// One element pair: does it pass, and how far apart is it.
struct ElementDiff {
  bool pass = true;
  double abs_diff = 0.0, rel_diff = 0.0;
  double ratio = 0.0;  ///< abs_diff / (atol + rtol |b|): above 1 fails
};

ElementDiff compareElement(double a, double b, double rtol, double atol) {
  ElementDiff d;
  // Non-finite values have no distance: they match exactly (NaN only with NaN) or not at all.
  if (!std::isfinite(a) || !std::isfinite(b)) {
    const bool same = (std::isnan(a) && std::isnan(b)) || a == b;
    if (!same) d = {false, kInf, kInf, kInf};
    return d;
  }
  d.abs_diff = std::fabs(a - b);
  if (d.abs_diff == 0.0) return d;
  const double tol = atol + rtol * std::fabs(b);
  d.pass = d.abs_diff <= tol;
  d.rel_diff = b == 0.0 ? kInf : d.abs_diff / std::fabs(b);
  d.ratio = tol > 0.0 ? d.abs_diff / tol : kInf;
  return d;
}

class FileComparer {
 public:
  FileComparer(const std::string& path_a, const std::string& path_b, const CompareOptions& options)
      : a_(guarded(path_a, [&] { return Hdf5Reader(path_a); })),
        b_(guarded(path_b, [&] { return Hdf5Reader(path_b); })),
        options_(options),
        selection_(options) {
    loadTime();
  }

  CompareResult run() {
    CompareResult result;
    result.path_a = a_.path();
    result.path_b = b_.path();
    const std::vector<std::string> in_a = guarded(a_.path(), [&] { return a_.datasetPaths(); });
    const std::vector<std::string> in_b = guarded(b_.path(), [&] { return b_.datasetPaths(); });
    std::set<std::string> all(in_a.begin(), in_a.end());
    all.insert(in_b.begin(), in_b.end());
    const std::set<std::string> set_a(in_a.begin(), in_a.end());
    const std::set<std::string> set_b(in_b.begin(), in_b.end());

    // A requested path that names nothing at all is a difference of its own: a typo in CI
    // must not pass silently.
    for (const std::string& requested : selection_.includes()) {
      const bool found = std::any_of(all.begin(), all.end(), [&](const std::string& p) {
        return prefixMatches(requested, p);
      });
      if (found) continue;
      DatasetComparison c;
      c.path = requested;
      c.status = CompareStatus::kMissing;
      c.message = "requested, but no such dataset or group in either file";
      result.datasets.push_back(std::move(c));
    }
    for (const std::string& path : all)
      if (selection_.selects(path))
        result.datasets.push_back(
            compareDataset(path, set_a.count(path) > 0, set_b.count(path) > 0));
    std::sort(
        result.datasets.begin(), result.datasets.end(),
        [](const DatasetComparison& x, const DatasetComparison& y) { return x.path < y.path; });
    return result;
  }

 private:
  /// /time of the reference (or of A without one), to give the worst row a time.
  void loadTime() {
    for (const Hdf5Reader* r : {&b_, &a_}) {
      const std::string time = outputPath(OutputDataset::kTime);
      const bool usable = guarded(r->path(), [&] {
        if (!r->isDataset(time)) return false;
        const Hdf5ValueKind kind = r->valueKind(time);
        return (kind == Hdf5ValueKind::kFloat || kind == Hdf5ValueKind::kInteger) &&
               r->shape(time).size() == 1;
      });
      if (!usable) continue;
      time_ = guarded(r->path(), [&] { return r->readDoubles(time).data; });
      has_time_ = true;
      return;
    }
  }

  DatasetComparison compareDataset(const std::string& path, bool in_a, bool in_b) {
    DatasetComparison c;
    c.path = path;
    c.in_a = in_a;
    c.in_b = in_b;
    if (!in_a || !in_b) {
      c.status = CompareStatus::kMissing;
      c.message = "only in " + (in_a ? a_.path() : b_.path()) + ", not in " +
                  (in_a ? b_.path() : a_.path());
      return c;
    }
    const Hdf5ValueKind kind_a = guarded(a_.path(), [&] { return a_.valueKind(path); });
    const Hdf5ValueKind kind_b = guarded(b_.path(), [&] { return b_.valueKind(path); });
    c.shape_a = guarded(a_.path(), [&] { return a_.shape(path); });
    c.shape_b = guarded(b_.path(), [&] { return b_.shape(path); });
    const auto numeric = [](Hdf5ValueKind k) {
      return k == Hdf5ValueKind::kFloat || k == Hdf5ValueKind::kInteger;
    };
    const auto kind_name = [&](Hdf5ValueKind k) {
      return numeric(k) ? "numbers" : k == Hdf5ValueKind::kString ? "strings" : "other values";
    };
    if (kind_a == Hdf5ValueKind::kOther && kind_b == Hdf5ValueKind::kOther) {
      c.status = CompareStatus::kSkipped;
      c.message = "neither numbers nor strings: not compared";
      return c;
    }
    if (numeric(kind_a) != numeric(kind_b) ||
        (kind_a == Hdf5ValueKind::kString) != (kind_b == Hdf5ValueKind::kString)) {
      c.status = CompareStatus::kType;
      c.message = std::string("A holds ") + kind_name(kind_a) + ", B holds " + kind_name(kind_b);
      return c;
    }
    if (c.shape_a != c.shape_b) {
      c.status = CompareStatus::kShape;
      c.message = "A is " + shapeText(c.shape_a) + ", B is " + shapeText(c.shape_b);
      return c;
    }
    c.is_string = kind_a == Hdf5ValueKind::kString;
    if (c.is_string)
      compareStrings(c);
    else
      compareNumbers(c);
    c.status = c.failing > 0 ? CompareStatus::kDiff : CompareStatus::kOk;
    if (c.has_worst) c.worst_component = componentName(c);
    if (c.has_worst && has_time_ && !c.shape_b.empty() &&
        c.shape_b[0] == static_cast<std::int64_t>(time_.size())) {
      c.has_worst_time = true;
      c.worst_time = time_[static_cast<size_t>(c.worst_index[0])];
    }
    return c;
  }

  /// The name of the worst element's column from the task group's component_names, or "".
  std::string componentName(const DatasetComparison& c) const {
    OutputDataset id;
    std::string task;
    if (c.worst_index.size() != 2 || !findOutputDataset(c.path, &id, &task)) return "";
    const OutputComponents columns = outputDataset(id).components;
    if (columns != OutputComponents::kTaskComponents &&
        columns != OutputComponents::kTaskRateComponents)
      return "";
    const std::string group = outputPath(OutputGroup::kTask, task);
    const char* names_attribute = outputAttributeName(OutputAttribute::kTaskComponentNames);
    for (const Hdf5Reader* r : {&b_, &a_}) {
      const std::vector<std::string> names = guarded(r->path(), [&] {
        if (!r->hasAttribute(group, names_attribute) ||
            r->attributeKind(group, names_attribute) != Hdf5ValueKind::kString)
          return std::vector<std::string>{};
        return r->readStringsAttribute(group, names_attribute);
      });
      const auto column = static_cast<size_t>(c.worst_index[1]);
      if (static_cast<std::int64_t>(names.size()) == c.shape_b[1]) return names[column];
    }
    return "";
  }

  void compareNumbers(DatasetComparison& c) const {
    const Hdf5Array a = guarded(a_.path(), [&] { return a_.readDoubles(c.path); });
    const Hdf5Array b = guarded(b_.path(), [&] { return b_.readDoubles(c.path); });
    c.elements = static_cast<std::int64_t>(b.data.size());
    double worst_ratio = -1.0;
    size_t worst = 0;
    for (size_t i = 0; i < b.data.size(); ++i) {
      const ElementDiff d = compareElement(a.data[i], b.data[i], options_.rtol, options_.atol);
      if (!d.pass) ++c.failing;
      c.max_abs_diff = std::max(c.max_abs_diff, d.abs_diff);
      c.max_rel_diff = std::max(c.max_rel_diff, d.rel_diff);
      if (d.abs_diff > 0.0 && d.ratio > worst_ratio) {
        worst_ratio = d.ratio;
        worst = i;
      }
    }
    if (worst_ratio < 0.0) return;  // identical
    c.has_worst = true;
    c.worst_index = unravel(static_cast<std::int64_t>(worst), b.shape);
    c.worst_a = a.data[worst];
    c.worst_b = b.data[worst];
  }

  void compareStrings(DatasetComparison& c) const {
    const std::vector<std::string> a = guarded(a_.path(), [&] { return a_.readStrings(c.path); });
    const std::vector<std::string> b = guarded(b_.path(), [&] { return b_.readStrings(c.path); });
    c.elements = static_cast<std::int64_t>(b.size());
    for (size_t i = 0; i < b.size(); ++i) {
      if (a[i] == b[i]) continue;
      if (c.failing++ == 0) {
        c.has_worst = true;
        c.worst_index = unravel(static_cast<std::int64_t>(i), c.shape_b);
        c.worst_string_a = a[i];
        c.worst_string_b = b[i];
      }
    }
  }

  Hdf5Reader a_, b_;
  const CompareOptions& options_;
  Selection selection_;
  bool has_time_ = false;
  std::vector<double> time_;
};

}  // namespace

const char* toString(CompareStatus status) {
  switch (status) {
    case CompareStatus::kOk:
      return "ok";
    case CompareStatus::kDiff:
      return "DIFF";
    case CompareStatus::kMissing:
      return "missing";
    case CompareStatus::kShape:
      return "shape";
    case CompareStatus::kType:
      return "type";
    case CompareStatus::kSkipped:
      return "skipped";
  }
  return "unknown";
}

int CompareResult::differing() const {
  return static_cast<int>(std::count_if(datasets.begin(), datasets.end(),
                                        [](const DatasetComparison& c) { return !c.passed(); }));
}

CompareInputError::CompareInputError(std::string file, std::string reason)
    : std::runtime_error(file + ": " + reason),
      file_(std::move(file)),
      reason_(std::move(reason)) {}

CompareResult compareFiles(const std::string& path_a, const std::string& path_b,
                           const CompareOptions& options) {
  // Written so that NaN fails too.
  if (!(options.rtol >= 0.0 && std::isfinite(options.rtol)))
    throw std::invalid_argument("rtol must be a finite non-negative number");
  if (!(options.atol >= 0.0 && std::isfinite(options.atol)))
    throw std::invalid_argument("atol must be a finite non-negative number");
  return FileComparer(path_a, path_b, options).run();
}

}  // namespace aiauv
