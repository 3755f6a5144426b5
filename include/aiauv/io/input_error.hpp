#pragma once
// Errors in user input files. Every message names the file, the key path and the line, so
// that "robot.yaml:42: links[3].mass_kg: must be positive" points straight at the problem.
#include <stdexcept>
#include <string>

namespace aiauv {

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
