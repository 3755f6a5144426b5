#pragma once
// Errors in user input files. Every message names the file, the key path and the line, so
// that "robot.yaml:42: links[3].mass_kg: must be positive" points straight at the problem.
#include <stdexcept>
#include <string>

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

class InputError : public std::runtime_error {
 public:
  /// line is 1-based; 0 means "no line" (e.g. the file could not be opened).
  InputError(std::string file, std::string key_path, int line, std::string message);

  const std::string& file() const { return file_; }
  const std::string& keyPath() const { return key_path_; }
  int line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_, key_path_, message_;
  int line_;
};

}  // namespace aiauv
