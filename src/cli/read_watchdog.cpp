#include "cli/read_watchdog.hpp"

#include <signal.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "aiauv/app/exit_codes.hpp"

namespace aiauv::cli {
namespace {

// Formatted before arming: the handlers may only call async-signal-safe functions.
char g_deadline_message[1024];
size_t g_deadline_size = 0;
char g_crash_message[1024];
size_t g_crash_size = 0;

void writeAndExit(const char* message, size_t size) {
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, message, size);
  ::_exit(exit_code::kUsage);
}

extern "C" void onReadDeadline(int) { writeAndExit(g_deadline_message, g_deadline_size); }
extern "C" void onReadCrash(int) { writeAndExit(g_crash_message, g_crash_size); }

size_t clamp(int n, size_t capacity) {
  return n < 0 ? 0 : std::min(static_cast<size_t>(n), capacity - 1);
}

void setHandler(int signo, void (*handler)(int)) {
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  ::sigaction(signo, &action, nullptr);
}

void setTimer(double seconds) {
  itimerval timer{};
  const double whole = std::floor(seconds);
  timer.it_value.tv_sec = static_cast<time_t>(whole);
  timer.it_value.tv_usec = static_cast<suseconds_t>((seconds - whole) * 1e6);
  // A deadline below a microsecond is one microsecond: a zero timer would mean none at all.
  if (seconds > 0.0 && timer.it_value.tv_sec == 0 && timer.it_value.tv_usec == 0)
    timer.it_value.tv_usec = 1;
  ::setitimer(ITIMER_REAL, &timer, nullptr);
}

}  // namespace

ReadWatchdog::ReadWatchdog(const std::string& file, double seconds) {
  // A crash inside libhdf5 on a corrupt file (tests/fuzz/known/) is reported as such.
  g_crash_size = clamp(std::snprintf(g_crash_message, sizeof g_crash_message,
                                     "error: %s: the HDF5 library crashed while reading (a "
                                     "corrupt file; if the file is sound, please report)\n",
                                     file.c_str()),
                       sizeof g_crash_message);
  setHandler(SIGSEGV, onReadCrash);
  setHandler(SIGBUS, onReadCrash);
  if (!(seconds > 0.0)) return;
  // The options refuse more than a year; compare's two files get twice that, still a year.
  seconds = std::min(seconds, kMaxReadTimeoutS);
  g_deadline_size = clamp(std::snprintf(g_deadline_message, sizeof g_deadline_message,
                                        "error: %s: reading did not finish within %g s (a corrupt "
                                        "file can make libhdf5 loop; --read-timeout-s sets the "
                                        "limit)\n",
                                        file.c_str(), seconds),
                          sizeof g_deadline_message);
  setHandler(SIGALRM, onReadDeadline);
  armed_ = true;
  setTimer(seconds);
}

ReadWatchdog::~ReadWatchdog() {
  if (armed_) setTimer(0.0);
  setHandler(SIGSEGV, SIG_DFL);
  setHandler(SIGBUS, SIG_DFL);
}

}  // namespace aiauv::cli
