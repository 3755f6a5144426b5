#pragma once
// Shared by the libFuzzer targets: a private scratch directory per process and file writing.
#include <string>

namespace aiauv::fuzz {

/// A directory created once per process (removed at exit), for inputs that must be files.
const std::string& scratchDir();
/// Writes bytes to scratchDir()/name (creating subdirectories) and returns the path.
std::string writeScratch(const std::string& name, const std::string& bytes);

}  // namespace aiauv::fuzz
