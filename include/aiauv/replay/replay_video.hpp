#pragma once
// Video of a replay (docs/replay.md): a software renderer draws the scene of the HTML page (the
// same link bodies, camera conventions, colours, arrows, trail, grid and water surface) into
// frames, written as an animated GIF (own encoder) or piped into ffmpeg for an H.264 MP4.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "aiauv/replay/replay_scene.hpp"

namespace aiauv {

/// Options that do not fit the runs (an empty time window); `view` exits 2.
class VideoOptionsError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct VideoOptions {
  int width = 960, height = 540;  ///< pixels (MP4: rounded down to even)
  double fps = 25.0;              ///< video frames per second
  double speed = 0.0;             ///< simulated s per video s; 0: the run in <= 20 s, >= 1
  double t_min_s = -1e300, t_max_s = 1e300;  ///< time window, clipped to the runs
  double azimuth_deg = -60.0, elevation_deg = 24.0;  ///< camera direction from the target
  bool follow = false;  ///< the target follows the first run's base link
};

/// An RGB image, row-major from the top, 3 bytes per pixel.
struct VideoFrame {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

/// The simulated times of the video's frames under options.
std::vector<double> videoFrameTimes(const std::vector<ReplayRun>& runs, const VideoOptions& options);

/// Renders the scene at simulated time t (the camera framing the whole of the runs, as the page).
VideoFrame renderReplayFrame(const std::vector<ReplayRun>& runs, double t,
                             const VideoOptions& options);

/// The pixel where an inertial point appears in renderReplayFrame's image (x right, y down),
/// false when behind the camera.
bool projectReplayPoint(const std::vector<ReplayRun>& runs, double t, const VideoOptions& options,
                        const Vec3& p_world, double& x, double& y);

/// An animated GIF of the runs (looping, 256 colours).
std::string replayGif(const std::vector<ReplayRun>& runs, const VideoOptions& options);

/// Writes an MP4 (H.264, yuv420p) through ffmpeg to a temporary file beside path and renames it
/// into place; false with the reason in error (no ffmpeg, ffmpeg failed) and nothing at path.
bool writeReplayMp4(const std::vector<ReplayRun>& runs, const VideoOptions& options,
                    const std::string& path, std::string& error);

}  // namespace aiauv
