#include "io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "aiauv/io/input_error.hpp"

namespace aiauv::io {
namespace {

std::string typeReason(mode_t mode, const std::string& what) {
  if (S_ISREG(mode)) return "";
  if (S_ISDIR(mode)) return "is a directory, not " + what;
  if (S_ISFIFO(mode)) return "is a FIFO (named pipe), not " + what;
  if (S_ISCHR(mode)) return "is a character device, not " + what;
  if (S_ISBLK(mode)) return "is a block device, not " + what;
  if (S_ISSOCK(mode)) return "is a socket, not " + what;
  return "is not a regular file";
}

/// Closes a file descriptor on every path.
class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

std::string sizeText(std::size_t bytes) {
  return std::to_string(bytes >> 20) + " MiB";
}

/// Length of the UTF-8 sequence starting with leading byte c, 0 if c cannot start one.
int sequenceLength(unsigned char c) {
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF) return 2;
  if (c >= 0xE0 && c <= 0xEF) return 3;
  if (c >= 0xF0 && c <= 0xF4) return 4;
  return 0;
}

/// Whether bytes [i, i + n) form a valid UTF-8 sequence (no overlongs, surrogates or > U+10FFFF).
bool validSequence(const std::string& text, std::size_t i, int n) {
  if (i + static_cast<std::size_t>(n) > text.size()) return false;
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[i + k]); };
  for (int k = 1; k < n; ++k)
    if ((byte(static_cast<std::size_t>(k)) & 0xC0) != 0x80) return false;
  if (n == 3 && byte(0) == 0xE0 && byte(1) < 0xA0) return false;   // overlong
  if (n == 3 && byte(0) == 0xED && byte(1) >= 0xA0) return false;  // surrogate
  if (n == 4 && byte(0) == 0xF0 && byte(1) < 0x90) return false;   // overlong
  if (n == 4 && byte(0) == 0xF4 && byte(1) >= 0x90) return false;  // > U+10FFFF
  return true;
}

}  // namespace

std::string nonRegularFileReason(const std::string& path, const std::string& what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) return typeReason(st.st_mode, what);
  const int err = errno;
  if (err == ELOOP) return "is a symbolic link loop";
  if (err == ENOENT && ::lstat(path.c_str(), &st) == 0) return "is a dangling symbolic link";
  if (err == ENOENT || err == ENOTDIR) return "file not found";
  return std::string("cannot access: ") + std::strerror(err);
}

bool entryExists(const std::string& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0;
}

std::string readRegularFile(const std::string& path, std::size_t max_bytes,
                            const std::string& what) {
  const std::string reason = nonRegularFileReason(path, what);
  if (!reason.empty()) throw InputError(path, "", 0, reason);
  const Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (fd.get() < 0)
    throw InputError(path, "", 0, std::string("cannot open file: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0 || !S_ISREG(st.st_mode))
    throw InputError(path, "", 0, "is not a regular file (it changed while being opened)");
  if (static_cast<std::size_t>(st.st_size) > max_bytes)
    throw InputError(path, "", 0,
                     "is too large: " + std::to_string(st.st_size) + " bytes, the limit is " +
                         sizeText(max_bytes));
  std::string text;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd.get(), buffer, sizeof buffer);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(path, "", 0, std::string("cannot read file: ") + std::strerror(errno));
    }
    text.append(buffer, static_cast<std::size_t>(n));
    // A file that grows while it is read is held to the same limit.
    if (text.size() > max_bytes)
      throw InputError(path, "", 0, "is too large: the limit is " + sizeText(max_bytes));
  }
  return text;
}

void checkUtf8Text(const std::string& text, const std::string& source) {
  const auto starts = [&](const char* bom, std::size_t n) {
    return text.size() >= n && text.compare(0, n, bom, n) == 0;
  };
  if (starts("\xFF\xFE", 2) || starts("\xFE\xFF", 2))
    throw InputError(source, "", 0,
                     "is UTF-16 (or UTF-32) encoded; save it as UTF-8 (YAML inputs must be UTF-8)");
  int line = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\0')
      throw InputError(source, "", line,
                       "contains a NUL byte (offset " + std::to_string(i) +
                           "): not a UTF-8 text file (UTF-16 or binary?)");
    const int n = sequenceLength(c);
    if (n == 0 || !validSequence(text, i, n))
      throw InputError(
          source, "", line,
          "invalid UTF-8 (byte offset " + std::to_string(i) + "); YAML inputs must be UTF-8 text");
    if (c == '\n') ++line;
    i += static_cast<std::size_t>(n);
  }
}

bool sameFile(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

}  // namespace aiauv::io
