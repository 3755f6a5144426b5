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

// Formatted before arming: the handler may only call async-signal-safe functions.
char g_message[1024];
size_t g_message_size = 0;

extern "C" void onReadDeadline(int) {
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, g_message, g_message_size);
  ::_exit(exit_code::kUsage);
}

void setTimer(double seconds) {
  itimerval timer{};
  const double whole = std::floor(seconds);
  timer.it_value.tv_sec = static_cast<time_t>(whole);
  timer.it_value.tv_usec = static_cast<suseconds_t>((seconds - whole) * 1e6);
  ::setitimer(ITIMER_REAL, &timer, nullptr);
}

}  // namespace

ReadWatchdog::ReadWatchdog(const std::string& file, double seconds) {
  // Beyond a year is "never" (and would overflow the timer's fields).
  if (!(seconds > 0.0) || seconds > 3.2e7) return;
  const int n = std::snprintf(g_message, sizeof g_message,
                              "error: %s: reading did not finish within %g s (a corrupt file can "
                              "make libhdf5 loop; --read-timeout-s sets the limit)\n",
                              file.c_str(), seconds);
  g_message_size = n < 0 ? 0 : std::min(static_cast<size_t>(n), sizeof g_message - 1);
  struct sigaction action {};
  action.sa_handler = onReadDeadline;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGALRM, &action, nullptr);
  setTimer(seconds);
}

ReadWatchdog::~ReadWatchdog() { setTimer(0.0); }

}  // namespace aiauv::cli
