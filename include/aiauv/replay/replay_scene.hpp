#pragma once
// The scene of a replay (docs/replay.md): everything `aiauv-sim view` draws of a run file,
// read once from the file and shared by the HTML page, the glTF export and the video renderer.
// Link bodies come from the robot description kept as provenance, poses from /links/* (or the
// forward kinematics of the recorded configuration when the file has no /links/*).
//
//   const ReplayRun run = loadReplayRun("run.h5", ReplayOptions{});
//   run.linkPosition(frame, link);  // inertial frame, m
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "aiauv/math/types.hpp"

namespace aiauv {

/// A run file that cannot be replayed (not a run, no samples, inconsistent shapes). Missing,
/// unreadable and corrupt files raise the reader's Hdf5Error.
class ReplayInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How a link's body is drawn, in its link frame.
enum class ReplayShape {
  kCylinder,  ///< along x from the origin to length_m, radius radius_m (strip-theory links)
  kBox,       ///< a `hull` link: length_m x 2 radius_m x 2 radius_m centred on centre_m
  kSphere,    ///< no description in the file: a marker of radius_m at the origin
};

struct ReplayLink {
  std::string name;
  int parent = -1;  ///< index of the parent link, -1 for the root
  ReplayShape shape = ReplayShape::kCylinder;
  double length_m = 0.0;
  double radius_m = 0.0;
  Vec3 centre_m = Vec3::Zero();  ///< kBox: the box centre, link frame
  bool in_fluid = true;          ///< false for `hydrodynamic_model: none`
};

struct ReplayActuator {
  std::string name;
  std::string type;  ///< thruster, rotor or torque
  int link = -1;
  Vec3 position_m = Vec3::Zero();  ///< link frame
  Vec3 direction = Vec3::UnitX();  ///< unit, link frame
  double limit = 0.0;              ///< |u| limit, N (N m for a torque source); 0 = unknown
};

/// One task of the controller: per frame, m components each of value, set-point, reference
/// and error, row-major (frame first).
struct ReplayTask {
  std::string name;
  std::string type;  ///< link_pose, link_position, link_orientation, joint_configuration, ...
  int link = -1;     ///< the task's link, -1 for joint and unknown tasks
  std::vector<std::string> components;  ///< x y z roll pitch yaw, or joint names
  std::vector<std::string> units;
  std::vector<double> value, setpoint, reference, error;  ///< frames x components
  int size() const { return static_cast<int>(components.size()); }
};

struct ReplayRun {
  std::string file;            ///< as given
  std::string name;            ///< run_name (scenario_name, else the file stem)
  std::string robot;           ///< robot name, or empty
  std::string controller;      ///< controller type, or empty (open loop)
  std::string status;          ///< completed, failed, interrupted (or another stored word)
  std::string status_message;  ///< why it failed or stopped
  double end_time_s = 0.0;     ///< the last recorded sample's time
  double duration_s = 0.0;     ///< the scenario's duration (0 if not stored)
  bool liquid = true;          ///< fluid density above 100 kg/m^3: a water surface is drawn
  int base_link = 0;           ///< the link of /base/* (the robot's base_link)

  std::size_t recorded_samples = 0;  ///< N of the file
  std::size_t stride = 1;            ///< every stride-th sample kept (and the last one)
  double output_rate_hz = 0.0;       ///< of the file (0 if not stored)
  std::vector<std::string> notes;    ///< what the viewer says about how the scene was made

  std::vector<double> time;  ///< frames, s
  std::vector<ReplayLink> links;
  std::vector<ReplayActuator> actuators;
  std::vector<double> link_position;    ///< frames x links x 3, inertial frame, m
  std::vector<double> link_quaternion;  ///< frames x links x 4, w x y z, link to inertial
  std::vector<double> thrust;           ///< frames x actuators (0 where not recorded)
  std::vector<unsigned char> saturated;  ///< frames x actuators, 1 where clipped
  std::vector<ReplayTask> tasks;         ///< in stack order

  std::size_t frames() const { return time.size(); }
  int numLinks() const { return static_cast<int>(links.size()); }
  int numActuators() const { return static_cast<int>(actuators.size()); }
  Vec3 linkPosition(std::size_t frame, int link) const;
  Quat linkQuaternion(std::size_t frame, int link) const;
  double thrustAt(std::size_t frame, int actuator) const {
    return thrust[frame * actuators.size() + static_cast<std::size_t>(actuator)];
  }
  bool saturatedAt(std::size_t frame, int actuator) const {
    return saturated[frame * actuators.size() + static_cast<std::size_t>(actuator)] != 0;
  }
};

struct ReplayOptions {
  /// Frames per simulated second at most; a file recorded faster keeps every k-th sample,
  /// k = ceil(output rate / max_rate_hz), and its last. 0 keeps every sample.
  double max_rate_hz = 30.0;
  /// At most this many frames (the stride grows until the run fits); 0 = no limit.
  std::size_t max_frames = 20000;
};

/// Reads a run file (docs/output.md) into a replay scene. Throws Hdf5Error for a missing,
/// unreadable or corrupt file and ReplayInputError for an HDF5 file that is not a run.
ReplayRun loadReplayRun(const std::string& path, const ReplayOptions& options);

/// The sample indices a run of n samples at rate_hz keeps under options (always the first
/// and the last), and the stride.
std::vector<std::size_t> replayFrameIndices(std::size_t n, double rate_hz,
                                            const ReplayOptions& options, std::size_t* stride);

}  // namespace aiauv
