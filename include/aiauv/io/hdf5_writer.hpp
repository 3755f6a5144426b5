#pragma once
// Streaming HDF5 writer for run outputs: appendable time series (unlimited first dimension,
// chunked, shuffle + deflate) buffered one chunk at a time, so memory does not grow with the
// run's length; plus fixed datasets and attributes. Object time stamps are not stored, so the
// same data gives identical datasets. The HDF5 C API stays behind this interface.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "aiauv/io/hdf5_error.hpp"
#include "aiauv/math/types.hpp"
#include "aiauv/system/record_sink.hpp"

namespace aiauv {

/// "1.10.8": the HDF5 library in use.
std::string hdf5Version();

/// Keeps the HDF5 library from installing its exit handler; call first thing in main(), before
/// any other HDF5 use. After a write error (disk full) the file cannot be closed cleanly, and
/// HDF5 1.10's handler then crashes at exit on the half-closed file; every file of ours is
/// closed explicitly, so the handler has nothing to do anyway.
void disableHdf5ExitHandler();

class Hdf5Writer final : public RecordSink {
 public:
  /// Creates (truncates) the file. chunk_samples: samples per chunk of every time series.
  explicit Hdf5Writer(const std::string& path, int chunk_samples = 512, int deflate_level = 4);
  ~Hdf5Writer() override;
  Hdf5Writer(const Hdf5Writer&) = delete;
  Hdf5Writer& operator=(const Hdf5Writer&) = delete;

  /// Declares a time series at dataset path `path` (groups are created as needed) whose samples
  /// have shape sample_shape (empty = scalar), e.g. {L, 3} for N x L x 3. Returns its handle.
  int addSeries(const std::string& path, const std::vector<int>& sample_shape,
                const std::string& units, const std::string& description);
  /// Appends one sample (prod(sample_shape) doubles, row-major).
  void append(int series, const double* sample);
  void append(int series, const Eigen::Ref<const VecX>& sample) { append(series, sample.data()); }
  // RecordSink
  int declare(const std::string& path, const std::vector<int>& shape, const std::string& units,
              const std::string& description) override {
    return addSeries(path, shape, units, description);
  }
  void put(int channel, const double* sample) override { append(channel, sample); }
  using RecordSink::put;

  /// Samples appended so far to a series.
  std::int64_t size(int series) const;

  /// A fixed array dataset (row-major data, shape dims).
  void writeArray(const std::string& path, const std::vector<double>& data,
                  const std::vector<int>& dims, const std::string& units) override;
  void writeStrings(const std::string& path, const std::vector<std::string>& values) override;

  /// Attributes on a group or dataset ("/" is the root). Overwrites an existing attribute.
  void setAttribute(const std::string& object, const std::string& name,
                    const std::string& value) override;
  void setAttribute(const std::string& object, const std::string& name, double value) override;
  void setAttribute(const std::string& object, const std::string& name,
                    std::int64_t value) override;
  /// A 1-D array of variable-length UTF-8 strings.
  void setAttributeStrings(const std::string& object, const std::string& name,
                           const std::vector<std::string>& values) override;

  /// Writes buffered samples and flushes the file to disk (readable by others after this).
  void flush() override;
  /// Flushes and closes; further calls are errors. Called by the destructor if needed.
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aiauv
