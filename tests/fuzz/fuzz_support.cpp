#include "fuzz_support.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace aiauv::fuzz {
namespace {

struct Scratch {
  std::string path;
  Scratch() {
    std::string pattern = (std::filesystem::temp_directory_path() / "aiauv-fuzz-XXXXXX").string();
    path = ::mkdtemp(pattern.data()) ? pattern : std::string("/tmp");
  }
  ~Scratch() {
    std::error_code ec;
    if (path != "/tmp") std::filesystem::remove_all(path, ec);
  }
};

}  // namespace

const std::string& scratchDir() {
  static const Scratch scratch;
  return scratch.path;
}

std::string writeScratch(const std::string& name, const std::string& bytes) {
  const std::filesystem::path path = std::filesystem::path(scratchDir()) / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  return path.string();
}

}  // namespace aiauv::fuzz
