#pragma once
// Reading user input files defensively (docs/reliability.md): only regular files of bounded
// size are read, so a FIFO, a device, a directory or a symbolic-link loop given as an input is
// refused with a message saying what it is instead of blocking or exhausting memory.
#include <cstddef>
#include <string>

namespace aiauv::io {

/// The documented maximum size of a YAML input (robot, state, scenario and referenced files).
constexpr std::size_t kMaxYamlFileBytes = std::size_t{16} << 20;  // 16 MiB

/// Why path cannot be read as a regular file ("file not found", "is a directory", "is a FIFO
/// (named pipe)", "is a character device", "is a symbolic link loop", ...); empty when it is a
/// regular file.
/// `what` names the expected content ("a YAML file") in the messages.
std::string nonRegularFileReason(const std::string& path, const std::string& what);

/// True when path names a directory entry of any kind (a dangling link or a loop included), so
/// that a search can stop at it and let the reader report what it is.
bool entryExists(const std::string& path);

/// The whole content of a regular file of at most max_bytes. Throws InputError(path, ...) with
/// the reason otherwise. Opened without blocking, and checked again after opening, so a file
/// replaced by a FIFO between the check and the open cannot block the process.
std::string readRegularFile(const std::string& path, std::size_t max_bytes,
                            const std::string& what);

/// Throws InputError(source, "", line, ...) unless text is UTF-8 without NUL bytes (a UTF-16
/// file, a binary file, a truncated multi-byte sequence). A UTF-8 byte-order mark is accepted.
void checkUtf8Text(const std::string& text, const std::string& source);

/// True when the two paths name the same existing file (device and inode).
bool sameFile(const std::string& a, const std::string& b);

}  // namespace aiauv::io
