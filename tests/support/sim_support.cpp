#include "support/sim_support.hpp"
#include "support/text_support.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace aiauv::test {
namespace fs = std::filesystem;

TempDir::TempDir() {
  std::string pattern = (fs::temp_directory_path() / "aiauv-test-XXXXXX").string();
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  if (::mkdtemp(buf.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = buf.data();
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string TempDir::file(const std::string& name) const {
  return path_ + "/" + name;
}

std::string TempDir::write(const std::string& name, const std::string& text) const {
  const std::string p = file(name);
  const fs::path parent = fs::path(p).parent_path();
  fs::create_directories(parent);
  std::ofstream out(p);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + p);
  return p;
}

std::vector<std::string> TempDir::entries(const std::string& sub) const {
  std::vector<std::string> out;
  const fs::path dir = sub.empty() ? fs::path(path_) : fs::path(path_) / sub;
  for (const auto& e : fs::directory_iterator(dir))
    out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string readTextFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool fileExists(const std::string& path) {
  std::error_code ec;
  return fs::exists(path, ec);
}

std::string sourcePath(const std::string& relative) {
  return std::string(AIAUV_SOURCE_DIR) + "/" + relative;
}
std::string exampleScenarioPath() {
  return sourcePath("scenarios/examples/open_loop_surge.yaml");
}
std::string openLoopProbeScenario(const std::string& name) {
  return "name: " + name +
         "\n"
         "robot: robots/eelume_table1.yaml\n"
         "duration_s: 0.5\n"
         "integrator: {method: rk4, step_s: 1.0e-3}\n"
         "open_loop:\n"
         "  thrust_n:\n"
         "    - {time_s: 0, value: [0, 0, 0, 20, 20, 0, 0]}\n"
         "output: {rate_hz: 20}\n";
}

std::string longOpenLoopScenario() {
  return "name: long_run\n"
         "robot: robots/eelume_table1.yaml\n"
         "duration_s: 10000\n"
         "integrator: {method: rk4, step_s: 1.0e-3}\n"
         "open_loop:\n"
         "  thrust_n:\n"
         "    - {time_s: 0, value: [0, 5, 0, 20, 20, -5, 0]}\n"
         "output: {rate_hz: 10, chunk_samples: 16}\n";
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    out.push_back(l);
  return out;
}

std::string table1RobotPath() {
  return sourcePath("configs/robots/eelume_table1.yaml");
}

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

CliResult runCli(const std::vector<std::string>& args, const std::string& cwd) {
  const std::string log = cwd + "/.cli-output.txt";
  std::string command = "cd " + shellQuote(cwd) + " && " + shellQuote(AIAUV_CLI_PATH);
  for (const std::string& a : args)
    command += " " + shellQuote(a);
  command += " >" + shellQuote(log) + " 2>&1 </dev/null";
  const int status = std::system(command.c_str());
  CliResult r;
  r.exit_code = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
  r.output = readTextFile(log);
  std::error_code ec;
  fs::remove(log, ec);
  return r;
}

pid_t spawnAiauvSim(const std::string& dir, const std::vector<std::string>& args,
                    const std::function<void()>& in_child) {
  std::vector<std::string> argv_storage{AIAUV_CLI_PATH};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_storage)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string log = dir + "/child.log";
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      ::close(fd);
    }
    for (int s : {SIGINT, SIGTERM, SIGHUP})
      ::signal(s, SIG_DFL);
    if (in_child) in_child();
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

int waitForExit(pid_t pid, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return -1;
}

bool waitForFile(const std::string& path, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!fileExists(path)) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

// ---- MemorySink --------------------------------------------------------------------------

int MemorySink::declare(const std::string& path, const std::vector<int>& shape,
                        const std::string& units, const std::string& description) {
  Series s;
  s.path = path;
  s.units = units;
  s.description = description;
  s.shape = shape;
  s.sample_size = std::accumulate(shape.begin(), shape.end(), 1, std::multiplies<int>());
  series_.push_back(std::move(s));
  return static_cast<int>(series_.size()) - 1;
}

void MemorySink::put(int channel, const double* sample) {
  Series& s = series_.at(static_cast<size_t>(channel));
  s.data.insert(s.data.end(), sample, sample + s.sample_size);
}

void MemorySink::setAttribute(const std::string& object, const std::string& name,
                              const std::string& value) {
  string_attributes_[object + "@" + name] = value;
}
void MemorySink::setAttribute(const std::string&, const std::string&, double) {}
void MemorySink::setAttribute(const std::string&, const std::string&, std::int64_t) {}
void MemorySink::setAttributeStrings(const std::string& object, const std::string& name,
                                     const std::vector<std::string>& values) {
  string_array_attributes_[object + "@" + name] = values;
}
void MemorySink::writeStrings(const std::string&, const std::vector<std::string>&) {}
void MemorySink::writeArray(const std::string&, const std::vector<double>&, const std::vector<int>&,
                            const std::string&) {}

const MemorySink::Series& MemorySink::series(const std::string& path) const {
  for (const Series& s : series_)
    if (s.path == path) return s;
  throw std::out_of_range("no series " + path);
}

const std::string& MemorySink::stringAttribute(const std::string& object,
                                               const std::string& name) const {
  return string_attributes_.at(object + "@" + name);
}

const std::vector<std::string>& MemorySink::stringsAttribute(const std::string& object,
                                                             const std::string& name) const {
  return string_array_attributes_.at(object + "@" + name);
}

bool MemorySink::has(const std::string& path) const {
  return std::any_of(series_.begin(), series_.end(),
                     [&](const Series& s) { return s.path == path; });
}

}  // namespace aiauv::test
