#include "aiauv/app/input_guard.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "aiauv/io/input_error.hpp"

namespace aiauv {
namespace {

std::string kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

std::string statProblem(const struct stat& st, std::uint64_t max_bytes) {
  if (!S_ISREG(st.st_mode)) return "not a regular file (" + kindOf(st.st_mode) + ")";
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes)
    return std::to_string(st.st_size) + " bytes, more than the limit of " +
           std::to_string(max_bytes) + " bytes";
  return "";
}

bool writeAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

/// The child: items from `first` on, one record per item ("INDEX OK SIZE\n" and SIZE bytes).
[[noreturn]] void isolatedChild(int fd, pid_t parent, std::size_t first, std::size_t count,
                                const std::function<std::string(std::size_t)>& fn) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(1);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGSEGV, SIGBUS, SIGALRM, SIGPIPE})
    ::signal(s, SIG_DFL);
  for (std::size_t i = first; i < count; ++i) {
    std::string text;
    int ok = 1;
    try {
      text = fn(i);
    } catch (const std::exception& e) {
      text = e.what();
      ok = 0;
    } catch (...) {
      text = "unknown exception";
      ok = 0;
    }
    char head[64];
    const int n = std::snprintf(head, sizeof head, "%zu %d %zu\n", i, ok, text.size());
    if (!writeAll(fd, head, static_cast<std::size_t>(n)) || !writeAll(fd, text.data(), text.size()))
      ::_exit(1);
  }
  ::_exit(0);
}

}  // namespace

std::string signalName(int signo) {
  if (const char* abbrev = ::sigabbrev_np(signo)) return std::string("SIG") + abbrev;
  return "signal " + std::to_string(signo);
}

std::string inputFileProblem(const std::string& path, std::uint64_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return errno == ENOENT ? "" : std::strerror(errno);
  return statProblem(st, max_bytes);
}

std::string readGuardedTextFile(const std::string& path, std::uint64_t max_bytes) {
  if (std::string why = inputFileProblem(path, max_bytes); !why.empty())
    throw InputError(path, "", 0, why);
  // O_NONBLOCK: a FIFO put in place after the check must not block the open.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) throw InputError(path, "", 0, std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  std::string why = ::fstat(fd, &st) != 0 ? std::strerror(errno) : statProblem(st, max_bytes);
  std::string text;
  if (why.empty()) {
    char buf[1 << 16];
    for (;;) {
      const ssize_t n = ::read(fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        why = std::string("cannot read: ") + std::strerror(errno);
        break;
      }
      if (n == 0) break;
      text.append(buf, static_cast<std::size_t>(n));
      if (text.size() > max_bytes) {
        why = "more than the limit of " + std::to_string(max_bytes) + " bytes";
        break;
      }
    }
  }
  ::close(fd);
  if (!why.empty()) throw InputError(path, "", 0, why);
  return text;
}

std::vector<IsolatedItem> runIsolated(std::size_t count,
                                      const std::function<std::string(std::size_t)>& fn,
                                      double timeout_s, const std::atomic<int>* stop) {
  using Clock = std::chrono::steady_clock;
  std::vector<IsolatedItem> out(count);
  const bool deadline = timeout_s > 0.0 && std::isfinite(timeout_s);
  const auto stopped = [&] { return stop && stop->load() != 0; };
  std::size_t next = 0;  // the first item without a record
  while (next < count) {
    if (stopped()) break;
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) {
      out[next].error = "cannot start a reader process (pipe failed)";
      ++next;
      continue;
    }
    std::fflush(nullptr);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) {
      ::close(fds[0]);
      ::close(fds[1]);
      out[next].error = "cannot start a reader process (fork failed)";
      ++next;
      continue;
    }
    if (pid == 0) {
      ::close(fds[0]);
      isolatedChild(fds[1], parent, next, count, fn);
    }
    ::close(fds[1]);
    std::string buffer;
    auto item_start = Clock::now();
    bool killed_for_deadline = false, killed_for_stop = false;
    for (;;) {
      // Complete records in the buffer.
      for (;;) {
        const std::size_t nl = buffer.find('\n');
        if (nl == std::string::npos) break;
        std::size_t index = 0, size = 0;
        int ok = 0;
        if (std::sscanf(buffer.c_str(), "%zu %d %zu", &index, &ok, &size) != 3) break;
        if (buffer.size() < nl + 1 + size) break;
        if (index < count) {
          IsolatedItem& item = out[index];
          item.ok = ok == 1;
          (item.ok ? item.text : item.error) = buffer.substr(nl + 1, size);
        }
        buffer.erase(0, nl + 1 + size);
        next = index + 1;
        item_start = Clock::now();
      }
      if (stopped()) {
        ::kill(pid, SIGKILL);
        killed_for_stop = true;
        break;
      }
      int wait_ms = 200;  // polls the stop flag at least this often
      if (deadline) {
        const double left =
            timeout_s - std::chrono::duration<double>(Clock::now() - item_start).count();
        if (left <= 0.0) {
          ::kill(pid, SIGKILL);
          killed_for_deadline = true;
          break;
        }
        wait_ms = std::min(wait_ms, static_cast<int>(std::ceil(left * 1e3)));
      }
      pollfd p{fds[0], POLLIN, 0};
      const int r = ::poll(&p, 1, wait_ms);
      if (r < 0 && errno != EINTR) break;
      if (r <= 0) continue;
      char buf[1 << 16];
      const ssize_t n = ::read(fds[0], buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;  // the child ended (or died)
      buffer.append(buf, static_cast<std::size_t>(n));
    }
    ::close(fds[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (killed_for_stop || next >= count) break;
    char why[160];
    if (killed_for_deadline)
      std::snprintf(why, sizeof why,
                    "reading did not finish within %g s (a corrupt file can make libhdf5 loop)",
                    timeout_s);
    else if (WIFSIGNALED(status))
      std::snprintf(why, sizeof why,
                    "the HDF5 library crashed while reading (%s; a corrupt file; if the file "
                    "is sound, please report)",
                    signalName(WTERMSIG(status)).c_str());
    else
      std::snprintf(why, sizeof why, "the reader process ended early (exit code %d)",
                    WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    out[next].error = why;
    ++next;
  }
  for (std::size_t i = next; i < count; ++i)
    if (!out[i].ok && out[i].error.empty()) out[i].error = "stopped by a signal";
  return out;
}

}  // namespace aiauv
