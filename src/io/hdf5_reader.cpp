#include "aiauv/io/hdf5_reader.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "io/hdf5_handle.hpp"
#include "io/input_file.hpp"

namespace aiauv {
namespace {

using Id = io::Hdf5Handle;

// Before a read allocates, its size is checked against a documented maximum and against what
// the file actually stores (docs/reliability.md): a corrupt or mutated dataspace can declare
// billions of elements that the file does not hold. Deflate compresses at most ~1032:1, so a
// dataset declaring more than kMaxCompression times its stored bytes (plus slack for small
// datasets with fill values) is corrupt or sparse.
constexpr double kMaxReadBytes = 2.0 * (1 << 30);  // 2 GiB per dataset or attribute
constexpr double kMaxCompression = 1100.0;
constexpr double kStorageSlackBytes = 1 << 20;
constexpr int kMaxRank = 32;  // H5S_MAX_RANK

/// "/a/b" -> {"a", "b"}; "/" and "" -> {}.
std::vector<std::string> splitPath(const std::string& path) {
  std::vector<std::string> parts;
  size_t i = 0;
  while (i < path.size()) {
    const size_t end = path.find('/', i);
    const size_t stop = end == std::string::npos ? path.size() : end;
    if (stop > i) parts.push_back(path.substr(i, stop - i));
    i = stop + 1;
  }
  return parts;
}

/// The absolute, normalised form of an object path ("base/position" -> "/base/position").
std::string absolutePath(const std::string& path) {
  std::string out;
  for (const std::string& part : splitPath(path))
    out += "/" + part;
  return out.empty() ? "/" : out;
}

Hdf5ValueKind kindOfType(hid_t type) {
  switch (H5Tget_class(type)) {
    case H5T_FLOAT:
      return Hdf5ValueKind::kFloat;
    case H5T_INTEGER:
      return Hdf5ValueKind::kInteger;
    case H5T_STRING:
      return Hdf5ValueKind::kString;
    default:
      return Hdf5ValueKind::kOther;
  }
}

const char* kindName(Hdf5ValueKind kind) {
  switch (kind) {
    case Hdf5ValueKind::kFloat:
      return "floating-point";
    case Hdf5ValueKind::kInteger:
      return "integer";
    case Hdf5ValueKind::kString:
      return "string";
    case Hdf5ValueKind::kOther:
      return "non-numeric, non-string";
  }
  return "unknown";
}

/// A dataset or an attribute: the two things values are read from. Both have a type, a
/// dataspace and a whole-object read; only the calls differ.
class ValueSource {
 public:
  ValueSource(Id id, bool attribute, std::string what)
      : id_(std::move(id)), attribute_(attribute), what_(std::move(what)) {}

  const std::string& what() const { return what_; }
  Id type() const {
    return Id(attribute_ ? H5Aget_type(id_.get()) : H5Dget_type(id_.get()), H5Tclose);
  }
  Id space() const {
    return Id(attribute_ ? H5Aget_space(id_.get()) : H5Dget_space(id_.get()), H5Sclose);
  }
  /// Bytes the file stores for the values (allocated chunks, compressed).
  double storedBytes() const {
    return static_cast<double>(attribute_ ? H5Aget_storage_size(id_.get())
                                          : H5Dget_storage_size(id_.get()));
  }
  herr_t read(hid_t mem_type, void* buffer) const {
    return attribute_ ? H5Aread(id_.get(), mem_type, buffer)
                      : H5Dread(id_.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer);
  }

 private:
  Id id_;
  bool attribute_;
  std::string what_;
};

herr_t reclaimVariableLength(hid_t type, hid_t space, void* buffer) {
#if H5_VERSION_GE(1, 12, 0)
  return H5Treclaim(type, space, H5P_DEFAULT, buffer);
#else
  return H5Dvlen_reclaim(type, space, H5P_DEFAULT, buffer);
#endif
}

/// Frees the strings of a variable-length read on every path.
class VariableLengthBuffer {
 public:
  VariableLengthBuffer(hid_t mem_type, hid_t space, std::vector<char*>& ptrs)
      : mem_type_(mem_type), space_(space), ptrs_(ptrs) {}
  ~VariableLengthBuffer() { reclaimVariableLength(mem_type_, space_, ptrs_.data()); }
  VariableLengthBuffer(const VariableLengthBuffer&) = delete;
  VariableLengthBuffer& operator=(const VariableLengthBuffer&) = delete;

 private:
  hid_t mem_type_, space_;
  std::vector<char*>& ptrs_;
};

struct VisitState {
  std::vector<std::string>* out;
};

herr_t collectDataset(hid_t group, const char* name, const H5L_info_t* info, void* data) {
  // Soft and external links are aliases or point outside the file: only hard links count.
  if (info->type != H5L_TYPE_HARD) return 0;
  Id object(H5Oopen(group, name, H5P_DEFAULT), H5Oclose);
  if (!object.valid()) return -1;
  if (H5Iget_type(object.get()) == H5I_DATASET)
    static_cast<VisitState*>(data)->out->push_back(std::string("/") + name);
  return 0;
}

herr_t collectMember(hid_t, const char* name, const H5L_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->push_back(name);
  return 0;
}

herr_t collectAttribute(hid_t, const char* name, const H5A_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->push_back(name);
  return 0;
}

}  // namespace

// ---- Hdf5Array ---------------------------------------------------------------------------

std::int64_t Hdf5Array::size() const {
  std::int64_t n = 1;
  for (std::int64_t d : shape)
    n *= d;
  return n;
}

double Hdf5Array::at(const std::vector<std::int64_t>& index) const {
  if (index.size() != shape.size())
    throw std::out_of_range("Hdf5Array::at: " + std::to_string(index.size()) +
                            " indices for rank " + std::to_string(shape.size()));
  std::int64_t flat = 0;
  for (size_t i = 0; i < shape.size(); ++i) {
    if (index[i] < 0 || index[i] >= shape[i])
      throw std::out_of_range("Hdf5Array::at: index " + std::to_string(index[i]) +
                              " out of range for dimension " + std::to_string(i) + " of size " +
                              std::to_string(shape[i]));
    flat = flat * shape[i] + index[i];
  }
  return data[static_cast<size_t>(flat)];
}

// ---- Hdf5Reader --------------------------------------------------------------------------

struct Hdf5Reader::Impl {
  std::string path;
  Id file;

  [[noreturn]] void fail(const std::string& object, const std::string& message) const {
    throw Hdf5Error("HDF5: " + path + (object.empty() ? "" : ": " + object) + ": " + message);
  }

  Id openObject(const std::string& object) const {
    const std::string abs = absolutePath(object);
    if (!exists(abs)) fail(abs, "no such group or dataset");
    Id id(H5Oopen(file.get(), abs.c_str(), H5P_DEFAULT), H5Oclose);
    if (!id.valid()) fail(abs, "cannot open");
    return id;
  }

  Id openDataset(const std::string& dataset) const {
    const std::string abs = absolutePath(dataset);
    if (!exists(abs)) fail(abs, "no such dataset");
    Id object(H5Oopen(file.get(), abs.c_str(), H5P_DEFAULT), H5Oclose);
    if (!object.valid()) fail(abs, "cannot open");
    if (H5Iget_type(object.get()) != H5I_DATASET) fail(abs, "is a group, not a dataset");
    Id id(H5Dopen2(file.get(), abs.c_str(), H5P_DEFAULT), H5Dclose);
    if (!id.valid()) fail(abs, "cannot open the dataset");
    return id;
  }

  ValueSource datasetSource(const std::string& dataset) const {
    return ValueSource(openDataset(dataset), false, absolutePath(dataset));
  }

  ValueSource attributeSource(const std::string& object, const std::string& name) const {
    const Id obj = openObject(object);
    const std::string what = absolutePath(object) + " attribute '" + name + "'";
    if (H5Aexists(obj.get(), name.c_str()) <= 0) fail(what, "no such attribute");
    Id attr(H5Aopen(obj.get(), name.c_str(), H5P_DEFAULT), H5Aclose);
    if (!attr.valid()) fail(what, "cannot open");
    return ValueSource(std::move(attr), true, what);
  }

  bool exists(const std::string& object) const {
    // H5Lexists fails (rather than returning false) when an intermediate group is missing, so
    // the path is checked one component at a time.
    std::string prefix;
    for (const std::string& part : splitPath(object)) {
      prefix += "/" + part;
      if (H5Lexists(file.get(), prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    }
    if (prefix.empty()) return true;  // the root
    // A dangling soft link exists as a link but names no object.
    return H5Oexists_by_name(file.get(), prefix.c_str(), H5P_DEFAULT) > 0;
  }

  H5I_type_t objectType(const std::string& object) const {
    const std::string abs = absolutePath(object);
    if (!exists(abs)) return H5I_BADID;
    Id id(H5Oopen(file.get(), abs.c_str(), H5P_DEFAULT), H5Oclose);
    return id.valid() ? H5Iget_type(id.get()) : H5I_BADID;
  }

  std::vector<std::int64_t> dims(const ValueSource& src) const {
    const Id space = src.space();
    if (!space.valid()) fail(src.what(), "cannot get the dataspace");
    const H5S_class_t cls = H5Sget_simple_extent_type(space.get());
    if (cls == H5S_NULL) return {0};
    if (cls == H5S_SCALAR) return {};
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 0 || rank > kMaxRank) fail(src.what(), "cannot get the rank");
    std::vector<hsize_t> d(static_cast<size_t>(rank));
    if (H5Sget_simple_extent_dims(space.get(), d.data(), nullptr) < 0)
      fail(src.what(), "cannot get the dimensions");
    // The element count as a double cannot overflow; 2^62 keeps Hdf5Array::size() exact.
    double elements = 1.0;
    for (hsize_t n : d)
      elements *= static_cast<double>(n);
    if (elements > 4.6e18) fail(src.what(), "declares an impossible number of elements");
    return std::vector<std::int64_t>(d.begin(), d.end());
  }

  /// Throws unless reading `elements` values of mem_bytes each is within the limits above.
  void checkReadSize(const ValueSource& src, hid_t file_type, std::int64_t elements,
                     size_t mem_bytes) const {
    const double n = static_cast<double>(elements);
    if (n * static_cast<double>(mem_bytes) > kMaxReadBytes)
      fail(src.what(), "holds " + std::to_string(elements) +
                           " elements, more than the reader's limit of 2 GiB per dataset");
    const double declared = n * static_cast<double>(H5Tget_size(file_type));
    const double stored = src.storedBytes();
    if (declared > kMaxCompression * stored + kStorageSlackBytes)
      fail(src.what(), "declares " + std::to_string(elements) + " elements but the file stores " +
                           std::to_string(static_cast<long long>(stored)) +
                           " bytes of them: a corrupt or truncated dataset");
  }

  Hdf5ValueKind kind(const ValueSource& src) const {
    const Id type = src.type();
    if (!type.valid()) fail(src.what(), "cannot get the datatype");
    return kindOfType(type.get());
  }

  Hdf5Array readNumeric(const ValueSource& src) const {
    const Hdf5ValueKind k = kind(src);
    if (k != Hdf5ValueKind::kFloat && k != Hdf5ValueKind::kInteger)
      fail(src.what(), std::string("holds ") + kindName(k) + " values, not numbers");
    Hdf5Array out;
    out.shape = dims(src);
    checkReadSize(src, src.type().get(), out.size(), sizeof(double));
    out.data.resize(static_cast<size_t>(out.size()));
    if (!out.data.empty() && src.read(H5T_NATIVE_DOUBLE, out.data.data()) < 0)
      fail(src.what(), "cannot read as double");
    return out;
  }

  std::vector<std::int64_t> readIntegers(const ValueSource& src) const {
    const Hdf5ValueKind k = kind(src);
    if (k != Hdf5ValueKind::kInteger)
      fail(src.what(), std::string("holds ") + kindName(k) + " values, not integers");
    Hdf5Array shape_only;
    shape_only.shape = dims(src);
    checkReadSize(src, src.type().get(), shape_only.size(), sizeof(std::int64_t));
    std::vector<std::int64_t> out(static_cast<size_t>(shape_only.size()));
    if (!out.empty() && src.read(H5T_NATIVE_INT64, out.data()) < 0)
      fail(src.what(), "cannot read as a 64-bit integer");
    return out;
  }

  std::vector<std::string> readText(const ValueSource& src) const {
    const Id file_type = src.type();
    if (!file_type.valid()) fail(src.what(), "cannot get the datatype");
    const Hdf5ValueKind k = kindOfType(file_type.get());
    if (k != Hdf5ValueKind::kString)
      fail(src.what(), std::string("holds ") + kindName(k) + " values, not strings");
    Hdf5Array shape_only;
    shape_only.shape = dims(src);
    const bool variable = H5Tis_variable_str(file_type.get()) > 0;
    checkReadSize(src, file_type.get(), shape_only.size(),
                  variable ? sizeof(char*) : H5Tget_size(file_type.get()));
    const size_t n = static_cast<size_t>(shape_only.size());
    std::vector<std::string> out;
    out.reserve(n);
    if (n == 0) return out;

    Id mem_type(H5Tcopy(H5T_C_S1), H5Tclose);
    if (!mem_type.valid()) fail(src.what(), "cannot copy the string type");
    H5Tset_cset(mem_type.get(), H5Tget_cset(file_type.get()));
    if (variable) {
      H5Tset_size(mem_type.get(), H5T_VARIABLE);
      std::vector<char*> ptrs(n, nullptr);
      const Id space = src.space();
      // Guarded before the read: a read that fails half-way may have allocated some strings.
      const VariableLengthBuffer strings(mem_type.get(), space.get(), ptrs);
      if (src.read(mem_type.get(), ptrs.data()) < 0) fail(src.what(), "cannot read the strings");
      for (char* p : ptrs)
        out.emplace_back(p ? p : "");
      return out;
    }
    // Fixed length: read the padded cells as they are and drop the padding.
    const size_t width = H5Tget_size(file_type.get());
    if (width == 0) fail(src.what(), "has a zero-size string type");
    H5Tset_size(mem_type.get(), width);
    const H5T_str_t pad = H5Tget_strpad(file_type.get());
    H5Tset_strpad(mem_type.get(), pad);
    std::vector<char> cells(n * width, '\0');
    if (src.read(mem_type.get(), cells.data()) < 0) fail(src.what(), "cannot read the strings");
    for (size_t i = 0; i < n; ++i) {
      const char* cell = cells.data() + i * width;
      size_t len = 0;
      while (len < width && cell[len] != '\0')
        ++len;
      if (pad == H5T_STR_SPACEPAD)
        while (len > 0 && cell[len - 1] == ' ')
          --len;
      out.emplace_back(cell, len);
    }
    return out;
  }

  template <typename T>
  T single(const std::vector<T>& values, const ValueSource& src) const {
    if (values.size() != 1)
      fail(src.what(), "holds " + std::to_string(values.size()) + " values, expected one");
    return values.front();
  }
};

Hdf5Reader::Hdf5Reader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  // Errors are reported through exceptions with context; HDF5's own stack dump is noise.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  impl_->path = path;
  const std::string reason = io::nonRegularFileReason(path, "an HDF5 file");
  if (reason == "file not found") impl_->fail("", "no such file");
  if (!reason.empty()) impl_->fail("", reason);
  if (H5Fis_hdf5(path.c_str()) <= 0) impl_->fail("", "not an HDF5 file");
  impl_->file = Id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!impl_->file.valid()) impl_->fail("", "cannot open for reading");
}

Hdf5Reader::~Hdf5Reader() = default;
Hdf5Reader::Hdf5Reader(Hdf5Reader&&) noexcept = default;
Hdf5Reader& Hdf5Reader::operator=(Hdf5Reader&&) noexcept = default;

const std::string& Hdf5Reader::path() const {
  return impl_->path;
}

bool Hdf5Reader::exists(const std::string& object) const {
  return impl_->exists(object);
}

bool Hdf5Reader::isGroup(const std::string& object) const {
  return impl_->objectType(object) == H5I_GROUP;
}

bool Hdf5Reader::isDataset(const std::string& object) const {
  return impl_->objectType(object) == H5I_DATASET;
}

std::vector<std::string> Hdf5Reader::datasetPaths() const {
  std::vector<std::string> out;
  VisitState state{&out};
  // H5Lvisit enters every group once, so hard-link cycles cannot loop.
  if (H5Lvisit(impl_->file.get(), H5_INDEX_NAME, H5_ITER_INC, &collectDataset, &state) < 0)
    impl_->fail("/", "cannot list the datasets");
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> Hdf5Reader::groupMembers(const std::string& group) const {
  if (!isGroup(group)) impl_->fail(absolutePath(group), "no such group");
  const Id g(H5Gopen2(impl_->file.get(), absolutePath(group).c_str(), H5P_DEFAULT), H5Gclose);
  if (!g.valid()) impl_->fail(absolutePath(group), "cannot open the group");
  std::vector<std::string> out;
  if (H5Literate(g.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, &collectMember, &out) < 0)
    impl_->fail(absolutePath(group), "cannot list the members");
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::int64_t> Hdf5Reader::shape(const std::string& dataset) const {
  return impl_->dims(impl_->datasetSource(dataset));
}

Hdf5ValueKind Hdf5Reader::valueKind(const std::string& dataset) const {
  return impl_->kind(impl_->datasetSource(dataset));
}

Hdf5Array Hdf5Reader::readDoubles(const std::string& dataset) const {
  return impl_->readNumeric(impl_->datasetSource(dataset));
}

std::vector<std::string> Hdf5Reader::readStrings(const std::string& dataset) const {
  return impl_->readText(impl_->datasetSource(dataset));
}

bool Hdf5Reader::hasAttribute(const std::string& object, const std::string& name) const {
  if (!exists(object)) return false;
  const Id obj = impl_->openObject(object);
  return H5Aexists(obj.get(), name.c_str()) > 0;
}

std::vector<std::string> Hdf5Reader::attributeNames(const std::string& object) const {
  const Id obj = impl_->openObject(object);
  std::vector<std::string> out;
  // Creation order is only indexed when the file asked for it; fall back to names.
  if (H5Aiterate2(obj.get(), H5_INDEX_CRT_ORDER, H5_ITER_INC, nullptr, &collectAttribute, &out) <
      0) {
    out.clear();
    if (H5Aiterate2(obj.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, &collectAttribute, &out) < 0)
      impl_->fail(absolutePath(object), "cannot list the attributes");
  }
  return out;
}

Hdf5ValueKind Hdf5Reader::attributeKind(const std::string& object, const std::string& name) const {
  return impl_->kind(impl_->attributeSource(object, name));
}

std::string Hdf5Reader::readStringAttribute(const std::string& object,
                                            const std::string& name) const {
  const ValueSource src = impl_->attributeSource(object, name);
  return impl_->single(impl_->readText(src), src);
}

std::vector<std::string> Hdf5Reader::readStringsAttribute(const std::string& object,
                                                          const std::string& name) const {
  return impl_->readText(impl_->attributeSource(object, name));
}

std::vector<std::int64_t> Hdf5Reader::attributeShape(const std::string& object,
                                                     const std::string& name) const {
  return impl_->dims(impl_->attributeSource(object, name));
}

double Hdf5Reader::readDoubleAttribute(const std::string& object, const std::string& name) const {
  const ValueSource src = impl_->attributeSource(object, name);
  return impl_->single(impl_->readNumeric(src).data, src);
}

std::int64_t Hdf5Reader::readIntAttribute(const std::string& object,
                                          const std::string& name) const {
  const ValueSource src = impl_->attributeSource(object, name);
  return impl_->single(impl_->readIntegers(src), src);
}

Hdf5Array Hdf5Reader::readDoublesAttribute(const std::string& object,
                                           const std::string& name) const {
  return impl_->readNumeric(impl_->attributeSource(object, name));
}

std::vector<std::int64_t> Hdf5Reader::readIntsAttribute(const std::string& object,
                                                        const std::string& name) const {
  return impl_->readIntegers(impl_->attributeSource(object, name));
}

// ---- run files ------------------------------------------------------------------------------

bool hasOutput(const Hdf5Reader& file, OutputDataset id, const std::string& task) {
  return file.isDataset(outputPath(id, task));
}

Hdf5Array readOutput(const Hdf5Reader& file, OutputDataset id, const std::string& task) {
  return file.readDoubles(outputPath(id, task));
}

std::vector<std::string> readOutputStrings(const Hdf5Reader& file, OutputDataset id) {
  return file.readStrings(outputPath(id));
}

std::string outputStringAttribute(const Hdf5Reader& file, const std::string& object,
                                  OutputAttribute id, const std::string& fallback) {
  const char* name = outputAttributeName(id);
  if (!file.hasAttribute(object, name) ||
      file.attributeKind(object, name) != Hdf5ValueKind::kString)
    return fallback;
  return file.readStringAttribute(object, name);
}

double outputNumberAttribute(const Hdf5Reader& file, const std::string& object, OutputAttribute id,
                             double fallback) {
  const char* name = outputAttributeName(id);
  if (!file.hasAttribute(object, name)) return fallback;
  const Hdf5ValueKind kind = file.attributeKind(object, name);
  if (kind != Hdf5ValueKind::kFloat && kind != Hdf5ValueKind::kInteger) return fallback;
  return file.readDoubleAttribute(object, name);
}

}  // namespace aiauv
