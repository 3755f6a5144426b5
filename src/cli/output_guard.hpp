#pragma once
// Refusing outputs that are inputs: `summary x.h5 --csv x.h5` would replace the run file with
// the table (docs/reliability.md). Files are compared by device and inode, so another name
// of the same file (a hard or symbolic link, "./x.h5") is caught too.
#include <string>
#include <vector>

namespace aiauv::cli {

/// A message when output_path (if not empty) or this process's stdout is the same file as one
/// of the inputs; empty otherwise.
std::string outputClash(const std::string& output_path, const std::vector<std::string>& inputs);

}  // namespace aiauv::cli
