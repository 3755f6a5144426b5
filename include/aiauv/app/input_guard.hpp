#pragma once
// The one guard of every read of a run file or a study manifest (docs/reliability.md): the path
// must be a regular file of bounded size (a FIFO would block the reader forever, /dev/zero
// would fill the memory), and reads that go through libhdf5, which can loop or crash on a
// corrupt file, run where neither hangs nor kills the caller. `summary` and `compare` check the
// file here and arm their in-process deadline (cli/read_watchdog.hpp: they may exit); `sweep`
// (resume, --collect) runs its reads in a child process under a deadline (runIsolated), since a
// sweep with workers must not exit from a signal handler.
//
//   if (const std::string why = inputFileProblem(path, kMaxRunFileBytes); !why.empty()) ...
//   const std::vector<IsolatedItem> r = runIsolated(n, [&](std::size_t i) { return check(i); },
//                                                   60.0, &stop_flag);
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace aiauv {

/// Largest run file read (bytes): far above any real output, a guard against devices.
constexpr std::uint64_t kMaxRunFileBytes = std::uint64_t{1} << 40;
/// Largest manifest read (bytes): a million cases with long values.
constexpr std::uint64_t kMaxManifestBytes = std::uint64_t{1} << 32;
/// Default deadline of one file read (s): generous for any real output (hundreds of MB read in
/// seconds), short against a cluster job's time limit.
constexpr double kDefaultReadTimeoutS = 60.0;
/// The longest deadline a read can have (s, about a year; the timer's fields overflow beyond).
constexpr double kMaxReadTimeoutS = 3.2e7;

/// Why path cannot be read as an input file: "" when it is a regular file of at most max_bytes,
/// and "" when nothing is there (the reader says "no such file" in its own words); otherwise
/// "not a regular file (a FIFO)" and the like, or its size against the limit. Never opens it.
std::string inputFileProblem(const std::string& path, std::uint64_t max_bytes);

/// A small text file (a manifest) after the checks of inputFileProblem, opened without
/// blocking and checked again on the open descriptor, read to at most max_bytes. Throws
/// InputError (file, no key, line 0) when it is missing or refused.
std::string readGuardedTextFile(const std::string& path, std::uint64_t max_bytes);

/// The result of one item of runIsolated.
struct IsolatedItem {
  bool ok = false;
  std::string text;   ///< what the function returned (ok)
  std::string error;  ///< why not: its exception, a crash (the signal), the deadline, a stop
};

/// Runs fn(0) ... fn(count - 1) in a child process (one child for as many items as it gets
/// through), each with a deadline of timeout_s (0 = none): an item whose function throws is an
/// error with the exception's message; one that crashes the child (a signal) or overruns its
/// deadline (the child is killed) is an error naming the signal or the deadline, and the next
/// item starts in a new child. Stops early (the remaining items are errors "stopped by a
/// signal") when *stop becomes non-zero. The child is killed if the caller dies.
std::vector<IsolatedItem> runIsolated(std::size_t count,
                                      const std::function<std::string(std::size_t)>& fn,
                                      double timeout_s, const std::atomic<int>* stop = nullptr);

/// "SIGKILL" for 9 (the abbreviation the C library knows, or "signal N").
std::string signalName(int signo);

}  // namespace aiauv
