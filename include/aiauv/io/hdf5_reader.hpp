#pragma once
// Read-only access to HDF5 files: the run outputs of Hdf5Writer (docs/output.md) and, in
// general, any file of numeric and string datasets with attributes. Backs the tests and the
// `compare` and `summary` commands. The HDF5 C API stays behind this interface; every failure
// is an Hdf5Error naming the file and the object.
//
//   const Hdf5Reader file("run.h5");
//   if (file.readStringAttribute("/", "status") != "completed") ...
//   const Hdf5Array position = file.readDoubles("/base/position");  // N x 3, row-major
//   const double z_last = position.at({position.shape[0] - 1, 2});
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "aiauv/io/hdf5_error.hpp"
#include "aiauv/system/output_layout.hpp"

namespace aiauv {

/// A numeric dataset as doubles in row-major (C) order with its shape ({} for a scalar).
struct Hdf5Array {
  std::vector<std::int64_t> shape;
  std::vector<double> data;

  int rank() const { return static_cast<int>(shape.size()); }
  /// Number of elements: the product of the shape (1 for a scalar, 0 if a dimension is 0).
  std::int64_t size() const;
  /// The element at a multi-index (one index per dimension); throws std::out_of_range.
  double at(const std::vector<std::int64_t>& index) const;
};

/// What kind of values a dataset or attribute holds.
enum class Hdf5ValueKind {
  kFloat,    ///< IEEE floating point
  kInteger,  ///< signed or unsigned integers
  kString,   ///< fixed- or variable-length strings
  kOther,    ///< compound, enum, opaque, reference, ... (not readable through this interface)
};

class Hdf5Reader {
 public:
  /// Opens an existing file read-only. Throws Hdf5Error if it is missing or not HDF5.
  explicit Hdf5Reader(const std::string& path);
  ~Hdf5Reader();
  Hdf5Reader(Hdf5Reader&&) noexcept;
  Hdf5Reader& operator=(Hdf5Reader&&) noexcept;
  Hdf5Reader(const Hdf5Reader&) = delete;
  Hdf5Reader& operator=(const Hdf5Reader&) = delete;

  const std::string& path() const;

  // ---- structure ---------------------------------------------------------------------------
  /// True when `object` ("/", "/base", "/base/position") names a group or dataset. Paths are
  /// absolute or relative to the root; a missing intermediate group is simply false.
  bool exists(const std::string& object) const;
  bool isGroup(const std::string& object) const;
  bool isDataset(const std::string& object) const;
  /// Every dataset reachable from the root through hard links, as absolute paths
  /// ("/base/position"), sorted. Soft and external links are not followed; a dataset hard-
  /// linked under two names is listed under both.
  std::vector<std::string> datasetPaths() const;
  /// The direct members of a group (names, not paths), sorted.
  std::vector<std::string> groupMembers(const std::string& group) const;

  // ---- datasets ----------------------------------------------------------------------------
  /// Current dimensions of a dataset ({} for a scalar dataset).
  std::vector<std::int64_t> shape(const std::string& dataset) const;
  Hdf5ValueKind valueKind(const std::string& dataset) const;
  /// A float or integer dataset of any rank, converted to double, row-major.
  Hdf5Array readDoubles(const std::string& dataset) const;
  /// A string dataset (variable or fixed length, scalar or any rank), flattened row-major.
  /// Fixed-length strings lose their padding.
  std::vector<std::string> readStrings(const std::string& dataset) const;

  // ---- attributes --------------------------------------------------------------------------
  /// `object` is "/" for the root or the path of a group or dataset.
  bool hasAttribute(const std::string& object, const std::string& name) const;
  /// Attribute names in creation order when tracked, else alphabetical (HDF5's name index).
  std::vector<std::string> attributeNames(const std::string& object) const;
  Hdf5ValueKind attributeKind(const std::string& object, const std::string& name) const;
  /// A string attribute holding one string (scalar or a single element).
  std::string readStringAttribute(const std::string& object, const std::string& name) const;
  /// A string attribute of any rank (a scalar gives one string), flattened row-major.
  std::vector<std::string> readStringsAttribute(const std::string& object,
                                                const std::string& name) const;
  /// Dimensions of an attribute ({} for a scalar), to tell a string from a list of one.
  std::vector<std::int64_t> attributeShape(const std::string& object,
                                           const std::string& name) const;
  /// A numeric attribute holding one value (float or integer, converted).
  double readDoubleAttribute(const std::string& object, const std::string& name) const;
  /// An integer attribute holding one value. A float attribute is an error (no rounding).
  std::int64_t readIntAttribute(const std::string& object, const std::string& name) const;
  /// A numeric attribute of any rank (float or integer, converted), row-major with its shape.
  Hdf5Array readDoublesAttribute(const std::string& object, const std::string& name) const;
  /// An integer attribute of any rank, flattened row-major. A float attribute is an error.
  std::vector<std::int64_t> readIntsAttribute(const std::string& object,
                                              const std::string& name) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// ---- run files (system/output_layout.hpp) ----------------------------------------------------

/// Whether a run file has a dataset of the layout (for `task`, of a task's group).
bool hasOutput(const Hdf5Reader& file, OutputDataset id, const std::string& task = "");
/// A numeric dataset of the layout.
Hdf5Array readOutput(const Hdf5Reader& file, OutputDataset id, const std::string& task = "");
/// A string dataset of the layout.
std::vector<std::string> readOutputStrings(const Hdf5Reader& file, OutputDataset id);
/// A string attribute of the layout on `object` ("/" for the root attributes), or `fallback`
/// when it is absent or not a string.
std::string outputStringAttribute(const Hdf5Reader& file, const std::string& object,
                                  OutputAttribute id, const std::string& fallback = "");
/// A numeric attribute of the layout on `object`, or `fallback` when absent or not a number.
double outputNumberAttribute(const Hdf5Reader& file, const std::string& object, OutputAttribute id,
                             double fallback);

}  // namespace aiauv
