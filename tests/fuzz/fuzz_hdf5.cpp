// The HDF5 reader and the run metrics on arbitrary bytes as a file: every outcome must be a
// result or an Hdf5Error, without huge allocations (the reader's size checks) or leaks.
#include <cstddef>
#include <cstdint>
#include <string>

#include "aiauv/io/hdf5_reader.hpp"
#include "aiauv/io/input_error.hpp"
#include "aiauv/analysis/run_metrics.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      aiauv::fuzz::writeScratch("run.h5", std::string(reinterpret_cast<const char*>(data), size));
  try {
    const aiauv::Hdf5Reader file(path);
    for (const std::string& dataset : file.datasetPaths()) {
      const aiauv::Hdf5ValueKind kind = file.valueKind(dataset);
      if (kind == aiauv::Hdf5ValueKind::kString)
        file.readStrings(dataset);
      else if (kind != aiauv::Hdf5ValueKind::kOther)
        file.readDoubles(dataset);
    }
    aiauv::computeRunMetrics(file, aiauv::MetricsOptions{});
  } catch (const aiauv::Hdf5Error&) {
  }
  return 0;
}
