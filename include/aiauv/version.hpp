#pragma once

namespace aiauv {
/// Semantic version of aiauv-sim, e.g. "0.1.0".
const char* versionString();
/// `git describe` of the source tree at the last build ("unknown" outside a git checkout).
const char* gitRevision();
/// CMake build type the library was compiled with (Release, Debug, ...).
const char* buildType();
}  // namespace aiauv
