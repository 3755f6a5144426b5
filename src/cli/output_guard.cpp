#include "cli/output_guard.hpp"

#include <sys/stat.h>
#include <unistd.h>

namespace aiauv::cli {
namespace {

bool sameInode(const struct stat& a, const struct stat& b) {
  return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

}  // namespace

std::string outputClash(const std::string& output_path, const std::vector<std::string>& inputs) {
  struct stat out {
  }, stdout_stat{};
  const bool has_output = !output_path.empty() && ::stat(output_path.c_str(), &out) == 0;
  // Only a regular file on stdout can be an input (a terminal or a pipe cannot).
  const bool stdout_file =
      ::fstat(STDOUT_FILENO, &stdout_stat) == 0 && S_ISREG(stdout_stat.st_mode);
  for (const std::string& input : inputs) {
    struct stat in {};
    if (::stat(input.c_str(), &in) != 0) continue;  // reported by the reader
    if (has_output && sameInode(out, in))
      return output_path + ": is the input file " + input + "; refusing to overwrite it";
    if (stdout_file && sameInode(stdout_stat, in))
      return "standard output is the input file " + input + "; refusing to write over it";
  }
  return "";
}

}  // namespace aiauv::cli
