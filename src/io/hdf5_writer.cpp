#include "aiauv/io/hdf5_writer.hpp"

#include <hdf5.h>
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <numeric>

#include "aiauv/system/output_layout.hpp"
#include "io/hdf5_handle.hpp"

namespace aiauv {
namespace {

using Handle = io::Hdf5Handle;

void check(herr_t status, const std::string& what) {
  if (status < 0) throw Hdf5Error("HDF5: cannot " + what);
}

struct Series {
  std::string path;
  Handle dataset;
  std::vector<hsize_t> sample_dims;
  hsize_t sample_size = 1;
  std::int64_t written = 0;    // samples in the file
  hsize_t buffered = 0;        // samples not yet written, at most one chunk
  std::vector<double> buffer;  // their values (empty for a sample of size 0: a robot without
                               // thrusters still records an N x 0 /actuators/thrust)
};

/// The dataset's filter pipeline (shuffle, then deflate) applied here, so that each chunk goes
/// to the file by H5Dwrite_chunk: the same zlib stream format that HDF5's deflate filter
/// writes and every reader inflates, from one z_stream reset per chunk instead of one set up
/// and torn down per chunk, with zlib's largest hash (memLevel 9: fewer collisions, faster at
/// level 1 than the default 8; docs/output.md, "Storage and reproducibility").
class ChunkEncoder {
 public:
  explicit ChunkEncoder(int level) {
    if (deflateInit2(&stream_, level, Z_DEFLATED, 15, 9, Z_DEFAULT_STRATEGY) != Z_OK)
      throw Hdf5Error("HDF5: cannot set up deflate (zlib)");
  }
  ~ChunkEncoder() { deflateEnd(&stream_); }
  ChunkEncoder(const ChunkEncoder&) = delete;
  ChunkEncoder& operator=(const ChunkEncoder&) = delete;

  /// Shuffles and deflates `count` doubles; returns the filter mask of H5Dwrite_chunk (bit 1:
  /// deflate skipped, as HDF5 skips its optional filter when the output would not be smaller)
  /// and the chunk's bytes in data()/size().
  std::uint32_t encode(const double* values, std::size_t count) {
    const std::size_t bytes = count * sizeof(double);
    shuffled_.resize(bytes);
    const auto* in = reinterpret_cast<const unsigned char*>(values);
    for (std::size_t b = 0; b < sizeof(double); ++b) {
      unsigned char* plane = shuffled_.data() + b * count;
      for (std::size_t e = 0; e < count; ++e)
        plane[e] = in[e * sizeof(double) + b];
    }
    deflated_.resize(bytes);
    if (deflateReset(&stream_) != Z_OK) throw Hdf5Error("HDF5: cannot reset deflate (zlib)");
    stream_.next_in = shuffled_.data();
    stream_.avail_in = static_cast<uInt>(bytes);
    stream_.next_out = deflated_.data();
    stream_.avail_out = static_cast<uInt>(bytes);
    const int status = deflate(&stream_, Z_FINISH);
    if (status == Z_STREAM_END) {
      size_ = bytes - stream_.avail_out;
      data_ = deflated_.data();
      return 0u;
    }
    if (status != Z_OK && status != Z_BUF_ERROR) throw Hdf5Error("HDF5: deflate (zlib) failed");
    size_ = bytes;  // no smaller: stored shuffled only
    data_ = shuffled_.data();
    return 1u << 1;
  }
  const unsigned char* data() const { return data_; }
  std::size_t size() const { return size_; }

 private:
  z_stream stream_{};
  std::vector<unsigned char> shuffled_, deflated_;
  const unsigned char* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace

struct Hdf5Writer::Impl {
  std::string path;
  Handle file;
  int chunk_samples = 512;
  int deflate_level = 4;
  std::vector<Series> series;
  std::unique_ptr<ChunkEncoder> encoder;

  Handle linkCreationPlist() const {
    Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "create a property list");
    check(H5Pset_create_intermediate_group(lcpl.get(), 1), "set intermediate groups");
    return lcpl;
  }

  Handle datasetPlist(const std::vector<hsize_t>& chunk) const {
    Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "create a property list");
    check(H5Pset_obj_track_times(dcpl.get(), 0), "disable time stamps");
    if (!chunk.empty()) {
      check(H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()), "set chunks");
      check(H5Pset_shuffle(dcpl.get()), "set shuffle");
      check(H5Pset_deflate(dcpl.get(), static_cast<unsigned>(deflate_level)), "set deflate");
    }
    return dcpl;
  }

  /// No raw-data chunk cache: the writer always writes whole chunks at chunk boundaries, so a
  /// chunk goes straight to the file. HDF5's default (1 MiB per dataset) keeps the written,
  /// compressed chunks of every dataset in memory, which made the resident set grow with the
  /// run's duration (~40 kB per simulated second at 20 Hz; docs/performance.md, "Memory").
  Handle datasetAccessPlist() const {
    Handle dapl(H5Pcreate(H5P_DATASET_ACCESS), H5Pclose, "create a property list");
    check(H5Pset_chunk_cache(dapl.get(), H5D_CHUNK_CACHE_NSLOTS_DEFAULT, 0,
                             H5D_CHUNK_CACHE_W0_DEFAULT),
          "disable the chunk cache");
    return dapl;
  }

  void writeBuffer(Series& s) {
    const hsize_t rows = s.buffered;
    if (rows == 0) return;
    std::vector<hsize_t> extent{static_cast<hsize_t>(s.written) + rows};
    extent.insert(extent.end(), s.sample_dims.begin(), s.sample_dims.end());
    check(H5Dset_extent(s.dataset.get(), extent.data()), "extend " + s.path);
    if (s.sample_size > 0) {
      // Every chunk starts at a chunk boundary (s.written) and is written whole through the
      // encoder, the last one padded with zeros beyond the extent, which readers never see.
      std::vector<hsize_t> offset(extent.size(), 0);
      offset[0] = static_cast<hsize_t>(s.written);
      s.buffer.resize(s.sample_size * static_cast<hsize_t>(chunk_samples), 0.0);
      if (!encoder) encoder = std::make_unique<ChunkEncoder>(deflate_level);
      const std::uint32_t mask = encoder->encode(s.buffer.data(), s.buffer.size());
      check(H5Dwrite_chunk(s.dataset.get(), H5P_DEFAULT, mask, offset.data(), encoder->size(),
                           encoder->data()),
            "write " + s.path);
    }
    s.written += static_cast<std::int64_t>(rows);
    s.buffered = 0;
    s.buffer.clear();
  }

  Handle openObject(const std::string& object) const {
    return Handle(H5Oopen(file.get(), object.c_str(), H5P_DEFAULT), H5Oclose, "open " + object);
  }

  /// A scalar attribute, or with `count` a 1-D one of that many elements.
  void writeAttribute(const std::string& object, const std::string& name, hid_t type,
                      const void* value, const hsize_t* count = nullptr) {
    Handle obj = openObject(object);
    const htri_t exists = H5Aexists(obj.get(), name.c_str());
    check(exists, "look up attribute " + name + " on " + object);
    if (exists > 0) check(H5Adelete(obj.get(), name.c_str()), "replace attribute " + name);
    Handle space(count ? H5Screate_simple(1, count, nullptr) : H5Screate(H5S_SCALAR), H5Sclose,
                 "create attribute space");
    Handle attr(H5Acreate2(obj.get(), name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                H5Aclose, "create attribute " + name + " on " + object);
    if (!count || *count > 0) check(H5Awrite(attr.get(), type, value), "write attribute " + name);
    check(attr.close(), "write attribute " + name);
  }

  /// Writes what is buffered and closes every dataset and the file, all of them even after a
  /// failure (so that the library holds nothing at exit); the first failure, or "".
  std::string closeAll() {
    std::string error;
    const auto note = [&](const std::string& what) {
      if (error.empty()) error = "HDF5: cannot " + what;
    };
    for (Series& s : series) {
      try {
        if (error.empty()) writeBuffer(s);  // after a failure, the file is abandoned anyway
      } catch (const Hdf5Error& e) {
        error = e.what();
      }
      if (s.dataset.close() < 0) note("write " + s.path + " (closing it)");
    }
    series.clear();
    if (file.valid() && file.close() < 0) note("close " + path);
    return error;
  }
};

std::string hdf5Version() {
  unsigned major = 0, minor = 0, release = 0;
  if (H5get_libversion(&major, &minor, &release) < 0) return "unknown";
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(release);
}

void disableHdf5ExitHandler() {
  // Negative only when the library is already initialised: the handler then stays, which
  // matters only after a write error.
  const herr_t status = H5dont_atexit();
  static_cast<void>(status);
}

Hdf5Writer::Hdf5Writer(const std::string& path, int chunk_samples, int deflate_level)
    : impl_(std::make_unique<Impl>()) {
  // Errors are reported through exceptions with context; HDF5's own stack dump is noise.
  check(H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr), "silence the HDF5 error stack");
  impl_->path = path;
  impl_->chunk_samples = chunk_samples;
  impl_->deflate_level = deflate_level;
  // Strong close: H5Fclose also closes whatever is still open in the file (after a failure).
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "create a property list");
  check(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG), "set the close degree");
  impl_->file = Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose,
                       "create " + path);
}

Hdf5Writer::~Hdf5Writer() {
  try {
    close();
  } catch (...) {
    // Destructors must not throw; an explicit close() reports the error.
  }
}

int Hdf5Writer::addSeries(const std::string& path, const std::vector<int>& sample_shape,
                          const std::string& units, const std::string& description) {
  Series s;
  s.path = path;
  for (int d : sample_shape)
    s.sample_dims.push_back(static_cast<hsize_t>(d));
  s.sample_size = std::accumulate(s.sample_dims.begin(), s.sample_dims.end(), hsize_t{1},
                                  std::multiplies<hsize_t>());
  std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED},
      chunk{static_cast<hsize_t>(impl_->chunk_samples)};
  for (hsize_t d : s.sample_dims) {
    dims.push_back(d);
    maxdims.push_back(d);
    chunk.push_back(d == 0 ? 1 : d);
  }
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxdims.data()),
               H5Sclose, "create space for " + path);
  s.dataset = Handle(H5Dcreate2(impl_->file.get(), path.c_str(), H5T_IEEE_F64LE, space.get(),
                                impl_->linkCreationPlist().get(), impl_->datasetPlist(chunk).get(),
                                impl_->datasetAccessPlist().get()),
                     H5Dclose, "create dataset " + path);
  s.buffer.reserve(s.sample_size * static_cast<hsize_t>(impl_->chunk_samples));
  impl_->series.push_back(std::move(s));
  const int id = static_cast<int>(impl_->series.size()) - 1;
  if (!units.empty()) setAttribute(path, outputAttributeName(OutputAttribute::kUnits), units);
  if (!description.empty())
    setAttribute(path, outputAttributeName(OutputAttribute::kDescription), description);
  return id;
}

void Hdf5Writer::append(int series, const double* sample) {
  Series& s = impl_->series.at(series);
  s.buffer.insert(s.buffer.end(), sample, sample + s.sample_size);
  ++s.buffered;
  if (s.buffered >= static_cast<hsize_t>(impl_->chunk_samples)) impl_->writeBuffer(s);
}

std::int64_t Hdf5Writer::size(int series) const {
  const Series& s = impl_->series.at(series);
  return s.written + static_cast<std::int64_t>(s.buffered);
}

void Hdf5Writer::writeArray(const std::string& path, const std::vector<double>& data,
                            const std::vector<int>& dims, const std::string& units) {
  std::vector<hsize_t> hdims(dims.begin(), dims.end());
  Handle space(H5Screate_simple(static_cast<int>(hdims.size()), hdims.data(), nullptr), H5Sclose,
               "create space for " + path);
  Handle ds(
      H5Dcreate2(impl_->file.get(), path.c_str(), H5T_IEEE_F64LE, space.get(),
                 impl_->linkCreationPlist().get(), impl_->datasetPlist({}).get(), H5P_DEFAULT),
      H5Dclose, "create dataset " + path);
  check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()),
        "write " + path);
  check(ds.close(), "write " + path);
  if (!units.empty()) setAttribute(path, outputAttributeName(OutputAttribute::kUnits), units);
}

void Hdf5Writer::writeStrings(const std::string& path, const std::vector<std::string>& values) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "copy string type");
  check(H5Tset_size(type.get(), H5T_VARIABLE), "set string size");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "set UTF-8");
  const hsize_t n = values.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, "create space for " + path);
  Handle ds(
      H5Dcreate2(impl_->file.get(), path.c_str(), type.get(), space.get(),
                 impl_->linkCreationPlist().get(), impl_->datasetPlist({}).get(), H5P_DEFAULT),
      H5Dclose, "create dataset " + path);
  std::vector<const char*> ptrs;
  for (const auto& v : values)
    ptrs.push_back(v.c_str());
  if (n > 0) {
    // Variable-length strings always pass through HDF5's conversion buffer, 1 MiB by default,
    // allocated and zeroed at every write: most of a short run's time went there. One
    // element's conversion needs at most a few tens of bytes.
    Handle xfer(H5Pcreate(H5P_DATASET_XFER), H5Pclose, "create transfer list");
    check(H5Pset_buffer(xfer.get(), std::max<size_t>(4096, 64 * values.size()), nullptr, nullptr),
          "set conversion buffer");
    check(H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, xfer.get(), ptrs.data()),
          "write " + path);
  }
  check(ds.close(), "write " + path);
}

void Hdf5Writer::setAttribute(const std::string& object, const std::string& name,
                              const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "copy string type");
  check(H5Tset_size(type.get(), H5T_VARIABLE), "set string size");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "set UTF-8");
  const char* ptr = value.c_str();
  impl_->writeAttribute(object, name, type.get(), &ptr);
}

void Hdf5Writer::setAttribute(const std::string& object, const std::string& name, double value) {
  impl_->writeAttribute(object, name, H5T_NATIVE_DOUBLE, &value);
}

void Hdf5Writer::setAttribute(const std::string& object, const std::string& name,
                              std::int64_t value) {
  impl_->writeAttribute(object, name, H5T_NATIVE_INT64, &value);
}

void Hdf5Writer::setAttributeStrings(const std::string& object, const std::string& name,
                                     const std::vector<std::string>& values) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "copy string type");
  check(H5Tset_size(type.get(), H5T_VARIABLE), "set string size");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "set UTF-8");
  std::vector<const char*> ptrs;
  for (const std::string& v : values)
    ptrs.push_back(v.c_str());
  const hsize_t n = values.size();
  impl_->writeAttribute(object, name, type.get(), ptrs.data(), &n);
}

void Hdf5Writer::flush() {
  if (impl_->file.get() < 0) throw Hdf5Error("HDF5: " + impl_->path + " is closed");
  for (Series& s : impl_->series)
    impl_->writeBuffer(s);
  check(H5Fflush(impl_->file.get(), H5F_SCOPE_GLOBAL), "flush " + impl_->path);
}

void Hdf5Writer::close() {
  if (!impl_ || !impl_->file.valid()) return;
  const std::string error = impl_->closeAll();
  if (!error.empty()) throw Hdf5Error(error);
}

}  // namespace aiauv
