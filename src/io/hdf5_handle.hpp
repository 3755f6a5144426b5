#pragma once
// RAII for one HDF5 identifier with its matching close function, shared by the HDF5 writer and
// reader (private: HDF5 stays out of the public headers).
#include <hdf5.h>

#include <string>

#include "aiauv/io/hdf5_error.hpp"

namespace aiauv::io {

class Hdf5Handle {
 public:
  Hdf5Handle() = default;
  /// Takes ownership of id (which may be invalid: check valid()).
  Hdf5Handle(hid_t id, herr_t (*closer)(hid_t)) : id_(id), closer_(closer) {}
  /// Takes ownership of id; throws Hdf5Error("HDF5: cannot <what>") if it is invalid.
  Hdf5Handle(hid_t id, herr_t (*closer)(hid_t), const std::string& what)
      : id_(id), closer_(closer) {
    if (id_ < 0) throw Hdf5Error("HDF5: cannot " + what);
  }
  ~Hdf5Handle() { reset(); }
  Hdf5Handle(Hdf5Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = -1; }
  Hdf5Handle& operator=(Hdf5Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      closer_ = o.closer_;
      o.id_ = -1;
    }
    return *this;
  }
  Hdf5Handle(const Hdf5Handle&) = delete;
  Hdf5Handle& operator=(const Hdf5Handle&) = delete;

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset() { close(); }
  /// Closes now and returns the close function's status (negative: it failed, e.g. the data it
  /// flushed could not be written). The handle is released either way.
  herr_t close() {
    herr_t status = 0;
    if (id_ >= 0 && closer_) status = closer_(id_);
    id_ = -1;
    return status;
  }

 private:
  hid_t id_ = -1;
  herr_t (*closer_)(hid_t) = nullptr;
};

}  // namespace aiauv::io
