#pragma once
// The documented process exit codes of aiauv-sim (docs/cli.md): the contract of the command line
// with shell scripts, sweeps and batch systems.

namespace aiauv {

/// Documented process exit codes of aiauv-sim (docs/cli.md).
namespace exit_code {
constexpr int kOk = 0;
constexpr int kRunFailed = 1;       ///< a simulation ran and failed (output has status "failed")
constexpr int kUsage = 2;           ///< bad command line
constexpr int kInvalidInput = 3;    ///< an input file is missing, unreadable or invalid
constexpr int kOutputError = 4;     ///< an output file could not be written
constexpr int kInternalError = 70;  ///< a bug (sysexits' EX_SOFTWARE): "please report"
constexpr int kHangup = 129;        ///< SIGHUP (128 + 1)
constexpr int kInterrupted = 130;   ///< SIGINT (128 + 2)
constexpr int kTerminated = 143;    ///< SIGTERM (128 + 15)
}  // namespace exit_code

}  // namespace aiauv
