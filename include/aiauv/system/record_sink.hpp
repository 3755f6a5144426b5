#pragma once
// Where recorded signals go. The simulator and control components declare named time series
// once and put one sample per output time; Hdf5Writer (io/hdf5_writer.hpp) writes them to HDF5.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "aiauv/math/types.hpp"

namespace aiauv {

/// A sink could not store data (disk full, file removed): the run cannot be recorded, so it
/// stops with an output error rather than a "failed" simulation status.
class RecordSinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RecordSink {
 public:
  virtual ~RecordSink() = default;
  /// A time series at `path` ("/base/position") whose samples have `shape` ({} = scalar).
  virtual int declare(const std::string& path, const std::vector<int>& shape,
                      const std::string& units, const std::string& description) = 0;
  /// One sample of prod(shape) doubles, row-major.
  virtual void put(int channel, const double* sample) = 0;
  void put(int channel, const Eigen::Ref<const VecX>& sample) { put(channel, sample.data()); }
  virtual void setAttribute(const std::string& object, const std::string& name,
                            const std::string& value) = 0;
  virtual void setAttribute(const std::string& object, const std::string& name, double value) = 0;
  virtual void setAttribute(const std::string& object, const std::string& name,
                            std::int64_t value) = 0;
  /// A one-dimensional string-array attribute (component names, per-component units). Like
  /// every attribute, on a group or series that exists: "/tasks/a" once a series below it is
  /// declared.
  virtual void setAttributeStrings(const std::string& object, const std::string& name,
                                   const std::vector<std::string>& values) = 0;
  virtual void writeStrings(const std::string& path, const std::vector<std::string>& values) = 0;
  virtual void writeArray(const std::string& path, const std::vector<double>& data,
                          const std::vector<int>& dims, const std::string& units) = 0;
  /// Makes everything written so far durable (periodic checkpoints of long runs).
  virtual void flush() = 0;
};

}  // namespace aiauv
