#include "app/text_file.hpp"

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
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw OutputError(path + ": cannot write");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw OutputError(path + ": cannot write: " + ec.message());
}

}  // namespace aiauv
