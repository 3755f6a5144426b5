#include "aiauv/io/input_error.hpp"

#include <utility>

namespace aiauv {
namespace {
std::string format(const std::string& file, const std::string& key, int line,
                   const std::string& message) {
  std::string out = file.empty() ? std::string("<input>") : file;
  if (line > 0) out += ":" + std::to_string(line);
  out += ": ";
  if (!key.empty()) out += key + ": ";
  out += message;
  return out;
}
}  // namespace

InputError::InputError(std::string file, std::string key_path, int line, std::string message)
    : std::runtime_error(format(file, key_path, line, message)),
      file_(std::move(file)),
      key_path_(std::move(key_path)),
      message_(std::move(message)),
      line_(line) {}

}  // namespace aiauv
