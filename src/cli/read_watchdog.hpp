#pragma once
// A deadline for reading run files. libhdf5 itself can loop forever on some corrupt files (a
// mutated global heap makes H5Aread spin: tests/fuzz/known/README.md), where no check of ours
// can run. `summary` and `compare` therefore arm a watchdog around each read: when the deadline
// passes, the process prints which file did not finish and exits 2 (unreadable input) from the
// signal handler, so a script or a sweep gets an answer instead of a job that never ends. For the
// same reason a segmentation fault or bus error during the read (libhdf5 can also crash on a
// corrupt global heap) prints which file was being read and exits 2 instead of dumping core.
#include <string>

#include "aiauv/app/input_guard.hpp"

namespace aiauv::cli {

using aiauv::kDefaultReadTimeoutS;

/// Arms SIGALRM for `seconds` (0 = no deadline; at least 1 µs, at most kMaxReadTimeoutS) and
/// the crash handlers on construction, disarms on destruction. One at a time per process. The
/// file checks of app/input_guard.hpp come first.
class ReadWatchdog {
 public:
  ReadWatchdog(const std::string& file, double seconds);
  ~ReadWatchdog();
  ReadWatchdog(const ReadWatchdog&) = delete;
  ReadWatchdog& operator=(const ReadWatchdog&) = delete;

 private:
  bool armed_ = false;
};

}  // namespace aiauv::cli
