// `aiauv-sim view RUN.h5... -o OUT.html|OUT.glb|OUT.gif|OUT.mp4`: a replay of run files
// (docs/replay.md). Every run file is read before anything is written; the output goes to a
// temporary file beside it and is renamed into place only when complete.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "aiauv/app/exit_codes.hpp"
#include "aiauv/app/scenario_runner.hpp"  // OutputError
#include "app/text_file.hpp"
#include "aiauv/replay/replay_export.hpp"
#include "aiauv/replay/replay_video.hpp"
#include "cli/commands.hpp"
#include "cli/number_checks.hpp"
#include "cli/output_guard.hpp"
#include "cli/read_watchdog.hpp"

namespace aiauv::cli {
namespace {

struct ViewCliOptions {
  std::vector<std::string> files;
  std::string output;
  double max_rate_hz = 30.0;
  std::size_t max_frames = 20000;
  double read_timeout_s = kDefaultReadTimeoutS;
  VideoOptions video;
  std::string camera;
  bool quiet = false;
};

enum class Format { kHtml, kGlb, kGif, kMp4 };

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool formatOf(const std::string& path, Format& format) {
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  if (ext == ".html" || ext == ".htm") format = Format::kHtml;
  else if (ext == ".glb") format = Format::kGlb;
  else if (ext == ".gif") format = Format::kGif;
  else if (ext == ".mp4") format = Format::kMp4;
  else return false;
  return true;
}

/// Hdf5Reader messages start with "HDF5: FILE: "; the file is printed once, in front.
std::string reasonWithoutFile(const std::string& what, const std::string& file) {
  for (const std::string& prefix : {"HDF5: " + file + ": ", file + ": "})
    if (what.rfind(prefix, 0) == 0) return what.substr(prefix.size());
  return what;
}

/// Why the output path cannot be written, checked before any work; empty when it can.
std::string outputProblem(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    return "is not a regular file (a directory, device or FIFO)";
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    return "its directory " + dir.string() + " does not exist";
  if (::access(dir.c_str(), W_OK) != 0) return "its directory " + dir.string() + " is not writable";
  return "";
}

bool parseCamera(const std::string& text, VideoOptions& video) {
  double az = 0, el = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf%c", &az, &el, &tail) != 2) return false;
  if (el < -89 || el > 89) return false;
  video.azimuth_deg = az;
  video.elevation_deg = el;
  return true;
}

}  // namespace

void registerView(CLI::App& app, int& exit_status) {
  auto opts = std::make_shared<ViewCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view", "Replay run files: a self-contained HTML page, a glTF file (.glb) or a video");
  cmd->add_option("runs", opts->files, "Run files (HDF5, docs/output.md); several are overlaid")
      ->required();
  cmd->add_option("-o,--output", opts->output,
                  "Output file; its extension picks the kind: .html (default: the run file "
                  "with .html), .glb, .gif, .mp4 (ffmpeg)");
  cmd->add_option("--max-rate", opts->max_rate_hz,
                  "HTML and video: frames per simulated second at most; faster files keep "
                  "every k-th sample (0 = all; default 30; .glb keeps all unless given)")
      ->check(finiteAtLeast(0.0));
  cmd->add_option("--max-frames", opts->max_frames,
                  "At most this many frames per run (0 = no limit; default 20000)");
  cmd->add_option("--width", opts->video.width, "Video width, pixels (default 960)")
      ->check(CLI::Range(16, 7680));
  cmd->add_option("--height", opts->video.height, "Video height, pixels (default 540)")
      ->check(CLI::Range(16, 4320));
  cmd->add_option("--fps", opts->video.fps, "Video frames per second (default 25)")
      ->check(finiteBetween(1.0, 120.0));
  cmd->add_option("--speed", opts->video.speed,
                  "Video: simulated seconds per second of video (default: the run in at most "
                  "20 s, at least 1)")
      ->check(finiteAtLeast(0.0, true));
  cmd->add_option("--tmin", opts->video.t_min_s, "Video: start time, s")->check(finiteNumber());
  cmd->add_option("--tmax", opts->video.t_max_s, "Video: end time, s")->check(finiteNumber());
  cmd->add_option("--camera", opts->camera,
                  "Video: camera azimuth and elevation in degrees, AZ,EL (default -60,24)");
  cmd->add_flag("--follow", opts->video.follow, "Video: the camera follows the base link");
  cmd->add_option("--read-timeout-s", opts->read_timeout_s,
                  "Give up on a file whose reading takes longer than this, s (0 = never; "
                  "default 60)")
      ->check(readTimeoutSeconds());
  cmd->add_flag("-q,--quiet", opts->quiet, "No summary line on stderr");
  CLI::Option* max_rate_option = cmd->get_option("--max-rate");
  cmd->callback([opts, &exit_status, max_rate_option]() {
    const auto start = std::chrono::steady_clock::now();
    if (opts->output.empty()) {
      if (opts->files.size() != 1) {
        std::cerr << "error: view: give -o OUT.html (or .glb, .gif, .mp4) for several runs\n";
        exit_status = exit_code::kUsage;
        return;
      }
      opts->output = std::filesystem::path(opts->files[0]).replace_extension(".html").string();
    }
    // Writing over a run file would destroy the input.
    if (const std::string clash = outputClash(opts->output, opts->files); !clash.empty()) {
      std::cerr << "error: " << clash << "\n";
      exit_status = exit_code::kUsage;
      return;
    }
    Format format = Format::kHtml;
    if (!formatOf(opts->output, format)) {
      std::cerr << "error: view: " << opts->output
                << ": unknown output kind (the extension must be .html, .glb, .gif or .mp4)\n";
      exit_status = exit_code::kUsage;
      return;
    }
    if (format == Format::kGlb && opts->files.size() != 1) {
      std::cerr << "error: view: a .glb holds one run; give one run file\n";
      exit_status = exit_code::kUsage;
      return;
    }
    if (!opts->camera.empty() && !parseCamera(opts->camera, opts->video)) {
      std::cerr << "error: view: --camera " << opts->camera
                << ": expected AZ,EL in degrees with -89 <= EL <= 89 (e.g. -60,24)\n";
      exit_status = exit_code::kUsage;
      return;
    }
    if (const std::string problem = outputProblem(opts->output); !problem.empty()) {
      std::cerr << "error: " << opts->output << ": cannot write the replay: " << problem << "\n";
      exit_status = exit_code::kOutputError;
      return;
    }
    if (format == Format::kHtml && !replayHtmlAvailable()) {
      std::cerr << "error: " << opts->output << ": cannot write an HTML replay: this aiauv-sim "
                   "was built without three.js (install Debian's libjs-three, e.g. with bash "
                   "scripts/setup.sh, and rebuild); .glb, .gif and .mp4 work without it\n";
      exit_status = exit_code::kOutputError;
      return;
    }
    // A .glb keeps every sample (one key per sample) unless --max-rate is given.
    ReplayOptions replay;
    replay.max_rate_hz =
        format == Format::kGlb && max_rate_option->count() == 0 ? 0.0 : opts->max_rate_hz;
    replay.max_frames = format == Format::kGlb && max_rate_option->count() == 0 ? 0
                                                                              : opts->max_frames;
    std::vector<ReplayRun> runs;
    bool failed = false;
    for (const std::string& f : opts->files) {
      try {
        const ReadWatchdog deadline(f, opts->read_timeout_s);
        runs.push_back(loadReplayRun(f, replay));
      } catch (const std::exception& e) {
        std::cerr << "error: " << f << ": " << reasonWithoutFile(e.what(), f) << "\n";
        failed = true;
      }
    }
    if (failed) {  // unreadable run files are a usage error (2), as for summary and compare
      exit_status = exit_code::kUsage;
      return;
    }
    std::string bytes, error;
    try {
      switch (format) {
        case Format::kHtml: bytes = replayHtml(runs); break;
        case Format::kGlb: bytes = replayGlb(runs.front()); break;
        case Format::kGif: bytes = replayGif(runs, opts->video); break;
        case Format::kMp4:
          if (!writeReplayMp4(runs, opts->video, opts->output, error)) {
            std::cerr << "error: " << opts->output << ": cannot write the video: " << error << "\n";
            exit_status = exit_code::kOutputError;
            return;
          }
          break;
      }
    } catch (const VideoOptionsError& e) {
      std::cerr << "error: view: " << e.what() << "\n";
      exit_status = exit_code::kUsage;
      return;
    }
    if (format != Format::kMp4) {
      try {
        writeFileAtomically(opts->output, bytes);
      } catch (const OutputError& e) {
        std::cerr << "error: " << e.what() << " (the replay)\n";
        exit_status = exit_code::kOutputError;
        return;
      }
    }
    if (!opts->quiet) {
      for (const ReplayRun& r : runs) {
        std::cerr << r.file << ": " << r.name << ", " << r.frames() << " frames of "
                  << r.recorded_samples << " samples";
        if (r.stride > 1) std::cerr << " (every " << r.stride << "th and the last)";
        std::cerr << ", " << r.status;
        if (r.status != "completed") std::cerr << " at t = " << r.end_time_s << " s";
        std::cerr << "\n";
        for (const std::string& note : r.notes) std::cerr << "note: " << r.file << ": " << note << "\n";
      }
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      struct stat st {};
      const double mb = ::stat(opts->output.c_str(), &st) == 0 ? static_cast<double>(st.st_size) / 1e6 : 0.0;
      std::fprintf(stderr, "wrote %s (%.2f MB) in %.2f s\n", opts->output.c_str(), mb, seconds);
    }
    exit_status = exit_code::kOk;
  });
}

}  // namespace aiauv::cli
