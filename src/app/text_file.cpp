#include "app/text_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "aiauv/app/scenario_runner.hpp"  // OutputError

namespace aiauv {

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  // A name of this process's own: a stale or foreign PATH.tmp (even a directory) is no obstacle.
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  std::error_code ec;
  {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      const std::string why = errno != 0 ? std::string(": ") + std::strerror(errno) : "";
      std::filesystem::remove(tmp, ec);
      throw OutputError(path + ": cannot write" + why);
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    throw OutputError(path + ": cannot write: " + why);
  }
}

}  // namespace aiauv
