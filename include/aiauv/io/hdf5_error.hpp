#pragma once
// The error of every HDF5 operation of io/ (writer, reader, handles): names the file and the
// object. Not a RecordSinkError: the reader is no record sink; the app maps a writer's
// Hdf5Error to exit code 4 and a reader's to 2.
#include <stdexcept>

namespace aiauv {

class Hdf5Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace aiauv
