// aiauv._core: the compiled part of the Python package (docs/python.md). Reads run files through
// the project's one reader (io/hdf5_reader.hpp, with its size checks) and computes the run
// metrics of `aiauv-sim summary` (analysis/run_metrics.hpp, summary_table.hpp), so that Python
// scripts and the command line read and measure a run the same way. The file is read with the
// GIL released; Python objects are made afterwards.
#include <hdf5.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "aiauv/analysis/run_metrics.hpp"
#include "aiauv/analysis/summary_table.hpp"
#include "aiauv/io/hdf5_error.hpp"
#include "aiauv/io/hdf5_reader.hpp"
#include "aiauv/system/output_layout.hpp"

namespace py = pybind11;

void registerRobot(py::module_& m);  // robot.cpp: aiauv._core.Robot
void registerRun(py::module_& m);    // run.cpp: aiauv._core.Scenario, aiauv._core.run
namespace aiauv::python {
void registerLawInputs(py::module_& m);  // python_velocity_law.cpp: aiauv._core.LawInputs
}

namespace {

/// The file could not be opened (missing, not a regular file, not HDF5): raised as
/// _core.OpenError so that Python can tell it from an error inside a file it opened.
class OpenError : public aiauv::Hdf5Error {
 public:
  using aiauv::Hdf5Error::Hdf5Error;
};

/// The file starts as an HDF5 file (its signature is there) but HDF5 cannot open it: a
/// truncated or corrupt file, raised as _core.CorruptError.
class CorruptError : public aiauv::Hdf5Error {
 public:
  using aiauv::Hdf5Error::Hdf5Error;
};

aiauv::Hdf5Reader openFile(const std::string& path) {
  try {
    return aiauv::Hdf5Reader(path);
  } catch (const aiauv::Hdf5Error& e) {
    // The reader has checked that it is a regular file; H5Fis_hdf5 only reads the signature.
    if (H5Fis_hdf5(path.c_str()) > 0) throw CorruptError(e.what());
    throw OpenError(e.what());
  }
}

struct Attribute {
  std::string name;
  aiauv::Hdf5ValueKind kind = aiauv::Hdf5ValueKind::kOther;
  std::vector<std::int64_t> shape;  // {} for a scalar
  std::vector<std::string> strings;
  std::vector<double> numbers;         // a float attribute, row-major
  std::vector<std::int64_t> integers;  // an integer attribute, row-major
};

struct Dataset {
  std::string path;
  aiauv::Hdf5ValueKind kind = aiauv::Hdf5ValueKind::kOther;
  std::vector<std::int64_t> shape;
  std::vector<double> numbers;
  std::vector<std::string> strings;
  std::vector<Attribute> attrs;
};

struct Group {
  std::string path;
  std::vector<Attribute> attrs;
};

struct FileContent {
  std::vector<Attribute> root;
  std::vector<Group> groups;  // every group but the root, in depth-first order of names
  std::vector<Dataset> datasets;
  std::vector<std::string> paths;  // every dataset of the file, read or not, sorted
};

std::vector<Attribute> readAttributes(const aiauv::Hdf5Reader& file, const std::string& object) {
  std::vector<Attribute> out;
  for (const std::string& name : file.attributeNames(object)) {
    Attribute a;
    a.name = name;
    a.kind = file.attributeKind(object, name);
    a.shape = file.attributeShape(object, name);
    switch (a.kind) {
      case aiauv::Hdf5ValueKind::kString:
        a.strings = file.readStringsAttribute(object, name);
        break;
      case aiauv::Hdf5ValueKind::kFloat:
        a.numbers = file.readDoublesAttribute(object, name).data;
        break;
      case aiauv::Hdf5ValueKind::kInteger:
        a.integers = file.readIntsAttribute(object, name);
        break;
      case aiauv::Hdf5ValueKind::kOther:
        break;
    }
    out.push_back(std::move(a));
  }
  return out;
}

void collectGroups(const aiauv::Hdf5Reader& file, const std::string& group,
                   std::vector<Group>& out) {
  for (const std::string& member : file.groupMembers(group)) {
    const std::string path = (group == "/" ? "/" : group + "/") + member;
    if (!file.isGroup(path)) continue;
    out.push_back(Group{path, readAttributes(file, path)});
    collectGroups(file, path, out);
  }
}

/// The file's attributes and groups, and the datasets of `only` that it has (every dataset
/// without `only`): a dataset left out is not opened, so its chunks are neither read nor
/// inflated.
FileContent readFile(const std::string& path, const std::optional<std::vector<std::string>>& only) {
  const aiauv::Hdf5Reader file = openFile(path);
  FileContent content;
  content.root = readAttributes(file, "/");
  collectGroups(file, "/", content.groups);
  content.paths = file.datasetPaths();
  std::vector<std::string> wanted;
  if (only) {
    wanted = *only;
    std::sort(wanted.begin(), wanted.end());
  }
  for (const std::string& p : content.paths) {
    if (only && !std::binary_search(wanted.begin(), wanted.end(), p)) continue;
    Dataset d;
    d.path = p;
    d.kind = file.valueKind(p);
    d.shape = file.shape(p);
    if (d.kind == aiauv::Hdf5ValueKind::kFloat || d.kind == aiauv::Hdf5ValueKind::kInteger) {
      d.numbers = file.readDoubles(p).data;
    } else if (d.kind == aiauv::Hdf5ValueKind::kString) {
      d.strings = file.readStrings(p);
    }
    d.attrs = readAttributes(file, p);
    content.datasets.push_back(std::move(d));
  }
  return content;
}

std::vector<py::ssize_t> dims(const std::vector<std::int64_t>& shape) {
  return std::vector<py::ssize_t>(shape.begin(), shape.end());
}

template <typename T>
py::array_t<T> numpyArray(const std::vector<std::int64_t>& shape, const std::vector<T>& values) {
  py::array_t<T> a(dims(shape));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

/// A scalar attribute as str, float or int; an array of numbers (any rank, as h5py reads it)
/// as a float64 or int64 numpy array of its shape; an array of strings as a list of str.
py::object attributeValue(const Attribute& a) {
  const bool scalar = a.shape.empty();
  switch (a.kind) {
    case aiauv::Hdf5ValueKind::kString:
      if (scalar && a.strings.size() == 1) return py::str(a.strings.front());
      return py::cast(a.strings);
    case aiauv::Hdf5ValueKind::kFloat:
      if (scalar && a.numbers.size() == 1) return py::float_(a.numbers.front());
      return numpyArray(a.shape, a.numbers);
    case aiauv::Hdf5ValueKind::kInteger:
      if (scalar && a.integers.size() == 1) return py::int_(a.integers.front());
      return numpyArray(a.shape, a.integers);
    case aiauv::Hdf5ValueKind::kOther:
      break;
  }
  return py::none();
}

py::dict attributeDict(const std::vector<Attribute>& attrs) {
  py::dict out;
  for (const Attribute& a : attrs)
    out[py::str(a.name)] = attributeValue(a);
  return out;
}

/// Float datasets as float64 (the file's doubles, unchanged); integer datasets as int64,
/// exact for |value| <= 2^53 (indices and counts); strings as an object array of str.
py::object datasetValue(const Dataset& d) {
  switch (d.kind) {
    case aiauv::Hdf5ValueKind::kFloat:
      return numpyArray(d.shape, d.numbers);
    case aiauv::Hdf5ValueKind::kInteger: {
      py::array_t<std::int64_t> a(dims(d.shape));
      std::int64_t* out = a.mutable_data();
      for (std::size_t i = 0; i < d.numbers.size(); ++i)
        out[i] = static_cast<std::int64_t>(d.numbers[i]);
      return std::move(a);
    }
    case aiauv::Hdf5ValueKind::kString: {
      py::list values = py::cast(d.strings);
      py::module_ np = py::module_::import("numpy");
      py::object a = np.attr("empty")(py::len(values), py::arg("dtype") = "object");
      for (std::size_t i = 0; i < d.strings.size(); ++i)
        a[py::int_(i)] = values[i];
      return a.attr("reshape")(py::tuple(py::cast(dims(d.shape))));
    }
    case aiauv::Hdf5ValueKind::kOther:
      break;
  }
  return py::none();
}

py::dict readRun(const std::string& path, const std::optional<std::vector<std::string>>& only) {
  FileContent content;
  {
    py::gil_scoped_release release;
    content = readFile(path, only);
  }
  py::dict groups;
  for (const Group& g : content.groups)
    groups[py::str(g.path)] = attributeDict(g.attrs);
  py::dict datasets;
  for (const Dataset& d : content.datasets)
    datasets[py::str(d.path)] = py::make_tuple(datasetValue(d), attributeDict(d.attrs));
  py::dict out;
  out["attrs"] = attributeDict(content.root);
  out["groups"] = groups;
  out["datasets"] = datasets;
  out["paths"] = py::cast(content.paths);
  return out;
}

/// The columns of `aiauv-sim summary --format csv` for one run, in its order: text as str,
/// counts as int, numbers as float (NaN where the CSV cell is empty).
py::dict summary(const std::string& path, const aiauv::MetricsOptions& options) {
  aiauv::SummaryTable table;
  {
    py::gil_scoped_release release;
    const aiauv::Hdf5Reader file = openFile(path);
    table = aiauv::summaryTable({aiauv::computeRunMetrics(file, options)});
  }
  py::dict out;
  const std::vector<aiauv::SummaryValue>& row = table.rows.front();
  for (std::size_t i = 0; i < table.names.size(); ++i) {
    out[py::str(table.names[i])] =
        std::visit([](const auto& v) -> py::object { return py::cast(v); }, row[i]);
  }
  return out;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() =
      "aiauv-sim's run-file reader, run metrics, robot model and in-process runs "
      "(docs/python.md)";
  // pybind11 tries the translators last registered first: the derived OpenError goes last.
  py::register_exception<aiauv::Hdf5Error>(m, "Hdf5Error", PyExc_RuntimeError);
  py::register_exception<OpenError>(m, "OpenError", PyExc_OSError);
  py::register_exception<CorruptError>(m, "CorruptError", PyExc_OSError);
  m.def("read", &readRun, py::arg("path"), py::arg("only") = py::none(),
        "Every attribute and group of an HDF5 file, and every dataset or, with `only` (a list "
        "of absolute paths), those of them that the file has: {'attrs', 'groups', 'datasets', "
        "'paths'}, 'paths' every dataset of the file, read or not");
  m.def(
      "summary",
      [](const std::string& path, double settle_band, double settle_floor_m,
         double settle_floor_rad, double steady_window_s, double min_segment_s) {
        aiauv::MetricsOptions options;
        options.settle_band = settle_band;
        options.settle_floor_m = settle_floor_m;
        options.settle_floor_rad = settle_floor_rad;
        options.steady_window_s = steady_window_s;
        options.min_segment_s = min_segment_s;
        return summary(path, options);
      },
      py::arg("path"), py::arg("settle_band") = aiauv::MetricsOptions{}.settle_band,
      py::arg("settle_floor_m") = aiauv::MetricsOptions{}.settle_floor_m,
      py::arg("settle_floor_rad") = aiauv::MetricsOptions{}.settle_floor_rad,
      py::arg("steady_window_s") = aiauv::MetricsOptions{}.steady_window_s,
      py::arg("min_segment_s") = aiauv::MetricsOptions{}.min_segment_s,
      "The run metrics of `aiauv-sim summary` as {column: value}, in the CSV's order");
  m.def("output_layout", &aiauv::outputLayoutJson,
        "The run file's layout as JSON, as `aiauv-sim schema output` prints it");
  registerRobot(m);
  aiauv::python::registerLawInputs(m);
  registerRun(m);
  m.attr("__version__") = AIAUV_VERSION;
}
