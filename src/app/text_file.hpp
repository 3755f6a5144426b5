#pragma once
// Whole small text files of the study directory (case files, job list, manifest, summary).
#include <string>

namespace aiauv {

/// The file's bytes ("" if it cannot be read).
std::string readTextFile(const std::string& path);
/// Writes PATH.tmp-PID and renames it over path, so that a reader (a resumed study, `--collect`, a
/// cluster job) never sees half a file. Throws OutputError.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace aiauv
