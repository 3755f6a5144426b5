#pragma once
// Support for the simulator tests (tests/test_sim_*.cpp): temporary directories, files,
// running the aiauv-sim binary, and an in-memory RecordSink for in-process runs.
#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "aiauv/math/types.hpp"
#include "aiauv/system/record_sink.hpp"

namespace aiauv::test {

/// A fresh directory under the system's temporary directory, removed with its contents.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::string& path() const { return path_; }
  /// path() + "/" + name.
  std::string file(const std::string& name) const;
  /// Writes text to file(name) and returns that path.
  std::string write(const std::string& name, const std::string& text) const;
  /// Names of the entries of the directory (or of its subdirectory sub), sorted.
  std::vector<std::string> entries(const std::string& sub = "") const;

 private:
  std::string path_;
};

std::string readTextFile(const std::string& path);
bool fileExists(const std::string& path);

/// AIAUV_SOURCE_DIR + "/" + relative.
std::string sourcePath(const std::string& relative);
/// The repository's example scenario and Table 1 robot.
std::string exampleScenarioPath();
std::string table1RobotPath();
/// A 0.5 s open-loop scenario (two thrusters at 20 N, RK4 1e-3 s, 20 Hz output) on the Table 1
/// robot of configs/, named `name`: the quick run of the CLI and reliability tests. Written
/// into a test's directory it finds the robot through the build's configs/.
std::string openLoopProbeScenario(const std::string& name);

/// Quotes an argument for /bin/sh.
std::string shellQuote(const std::string& s);

struct CliResult {
  int exit_code = -1;  ///< the process's exit status; -1 if it did not exit normally
  std::string output;  ///< stdout and stderr together
};
/// Runs AIAUV_CLI_PATH with args in directory cwd (through /bin/sh, output captured).
CliResult runCli(const std::vector<std::string>& args, const std::string& cwd);

/// Starts AIAUV_CLI_PATH with args in directory dir, stdout and stderr to dir/child.log;
/// in_child (if any) runs in the child before exec (resource limits, signal dispositions).
pid_t spawnAiauvSim(const std::string& dir, const std::vector<std::string>& args,
                    const std::function<void()>& in_child = {});
/// Waits up to timeout for the child and returns its wait status; kills it (SIGKILL) and
/// returns -1 if it does not end in time.
int waitForExit(pid_t pid, std::chrono::seconds timeout);
/// Waits up to timeout until path exists.
bool waitForFile(const std::string& path, std::chrono::seconds timeout);

/// Keeps every declared series in memory (row-major samples) plus the attributes written.
class MemorySink final : public RecordSink {
 public:
  struct Series {
    std::string path, units, description;
    std::vector<int> shape;
    int sample_size = 1;
    std::vector<double> data;
    long samples() const { return static_cast<long>(data.size()) / sample_size; }
    /// Entry i of sample k.
    double at(long k, int i = 0) const { return data[static_cast<size_t>(k * sample_size + i)]; }
  };

  int declare(const std::string& path, const std::vector<int>& shape, const std::string& units,
              const std::string& description) override;
  void put(int channel, const double* sample) override;
  using RecordSink::put;
  void setAttribute(const std::string& object, const std::string& name,
                    const std::string& value) override;
  void setAttribute(const std::string& object, const std::string& name, double value) override;
  void setAttribute(const std::string& object, const std::string& name,
                    std::int64_t value) override;
  void setAttributeStrings(const std::string& object, const std::string& name,
                           const std::vector<std::string>& values) override;
  void writeStrings(const std::string& path, const std::vector<std::string>& values) override;
  void writeArray(const std::string& path, const std::vector<double>& data,
                  const std::vector<int>& dims, const std::string& units) override;
  void flush() override {}

  /// A string or string-array attribute written so far; throws std::out_of_range if none.
  const std::string& stringAttribute(const std::string& object, const std::string& name) const;
  const std::vector<std::string>& stringsAttribute(const std::string& object,
                                                   const std::string& name) const;

  /// The series declared at path; fails the test (throws) if there is none.
  const Series& series(const std::string& path) const;
  bool has(const std::string& path) const;

 private:
  std::vector<Series> series_;
  std::map<std::string, std::string> string_attributes_;
  std::map<std::string, std::vector<std::string>> string_array_attributes_;
};

}  // namespace aiauv::test
