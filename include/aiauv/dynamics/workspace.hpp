#pragma once
// Mutable workspace of the dynamics algorithms, sized once from a RobotModel (the Pinocchio
// Model/Data split). Nothing in the hot path allocates once a workspace exists. Per-link arrays
// are indexed by link index, per-joint arrays by joint index.
//
// The workspace also holds the state its stages are computed for and a stamp per stage
// (dynamics/stages.hpp asks for stages): whoever writes a stage records it, whoever reads one
// checks it, so a workspace lent from one user to another needs no flags between them.
#include <array>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <vector>

#include "aiauv/dynamics/plant_state.hpp"
#include "aiauv/math/spatial.hpp"
#include "aiauv/model/robot_model.hpp"

namespace aiauv {

/// The stages of a dynamics evaluation a DynamicsWorkspace holds, in their fixed order: a stage
/// requires only earlier ones (stagePrerequisites). Each is a function of the workspace's
/// configuration, or of its configuration and velocity (stageReadsVelocity); the model is the
/// workspace's (a workspace serves models of one content: the one it is sized from).
enum class Stage : std::uint8_t {
  kKinematics,         ///< poses, joint axes and points: updateKinematics
  kVelocities,         ///< twists, relative twists, J_dot zeta: updateVelocities
  kRestoringWrenches,  ///< restoring_link_wrench and g (restoring_force): computeRestoringForce
  kBiasWrenches,       ///< bias_link_wrench: computeNonlinearLinkWrenches
  kMassMatrix,         ///< mass_matrix, M by CRBA: computeMassMatrix
  kActuationMatrix,    ///< actuation_matrix, B(q): computeActuationMatrix (actuation layer)
};
constexpr int kNumStages = 6;

/// A set of stages (a bit per stage).
class StageSet {
 public:
  constexpr StageSet() = default;
  constexpr StageSet(std::initializer_list<Stage> stages) {
    for (Stage s : stages)
      bits_ |= bit(s);
  }
  constexpr bool contains(Stage s) const { return (bits_ & bit(s)) != 0; }
  constexpr bool empty() const { return bits_ == 0; }
  constexpr StageSet& add(Stage s) {
    bits_ |= bit(s);
    return *this;
  }
  constexpr StageSet& add(StageSet other) {
    bits_ |= other.bits_;
    return *this;
  }
  constexpr bool operator==(StageSet other) const { return bits_ == other.bits_; }

 private:
  static constexpr std::uint8_t bit(Stage s) {
    return static_cast<std::uint8_t>(1u << static_cast<unsigned>(s));
  }
  std::uint8_t bits_ = 0;
};

/// The stages a stage is computed from (all earlier in the order). Bias wrenches also reuse the
/// restoring wrenches when those are current, without requiring them (the same sums either way).
constexpr StageSet stagePrerequisites(Stage s) {
  switch (s) {
    case Stage::kKinematics:
      return {};
    case Stage::kBiasWrenches:
      return {Stage::kKinematics, Stage::kVelocities};
    default:
      return {Stage::kKinematics};
  }
}
/// Whether a stage depends on the velocity (else on the configuration only).
constexpr bool stageReadsVelocity(Stage s) {
  return s == Stage::kVelocities || s == Stage::kBiasWrenches;
}
const char* stageName(Stage s);

namespace workspace_detail {
/// Whether n doubles have the same bits: +0 and -0 differ, a NaN equals itself (the same bits
/// give the same stage values, which == on doubles does not promise). Inline and without a
/// branch per entry: the state compares run several times per right-hand side.
inline bool sameBits(const double* a, const double* b, Eigen::Index n) {
  std::uint64_t differ = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    std::uint64_t x, y;
    std::memcpy(&x, a + i, sizeof x);
    std::memcpy(&y, b + i, sizeof y);
    differ |= x ^ y;
  }
  return differ == 0;
}
}  // namespace workspace_detail

struct DynamicsWorkspace {
  explicit DynamicsWorkspace(const RobotModel& model);

  // The state the stages are computed for. A write that changes a bit of it starts a new
  // generation (configuration: every stage is stale; velocity: the velocity stages); a write of
  // the same bits changes nothing, so the stages computed for that state stay current. The
  // compare is inline; the workspace's own state (a stage function called by computeStage)
  // is not compared with itself.
  void setConfiguration(const Configuration& config) {
    if (&config == &config_ || sameConfiguration(config)) return;
    assignConfiguration(config);
  }
  void setVelocity(const Eigen::Ref<const VecX>& zeta) {
    if (zeta.size() == zeta_.size() &&
        (zeta.data() == zeta_.data() ||
         workspace_detail::sameBits(zeta.data(), zeta_.data(), zeta.size())))
      return;
    assignVelocity(zeta);
  }
  void setState(const PlantState& state) {
    setConfiguration(state.config);
    setVelocity(state.zeta);
  }
  const Configuration& configuration() const { return config_; }
  const VecX& velocity() const { return zeta_; }

  /// Whether stage s holds the values of the current state: computed since the state's last
  /// change, from prerequisites that were current.
  bool isCurrent(Stage s) const {
    const std::uint64_t input = stageReadsVelocity(s) ? state_generation_ : config_generation_;
    return stamp_[static_cast<int>(s)] == input;
  }
  /// Called by the function that has just computed stage s from the workspace's state (and its
  /// prerequisites' values): s is current if its prerequisites were; counts the computation.
  /// Inline: with s known at the call, the prerequisites' checks fold to one or two compares.
  void markComputed(Stage s) {
    const StageSet required = stagePrerequisites(s);
    bool prerequisites_current = true;
    for (int k = 0; k < static_cast<int>(s); ++k) {
      const auto p = static_cast<Stage>(k);
      if (required.contains(p) && !isCurrent(p)) prerequisites_current = false;
    }
    const std::uint64_t input = stageReadsVelocity(s) ? state_generation_ : config_generation_;
    stamp_[static_cast<int>(s)] = prerequisites_current ? input : 0;
    ++count_[static_cast<int>(s)];
  }
  /// How often stage s has been computed in this workspace (reuse shows as no increase).
  std::uint64_t computations(Stage s) const { return count_[static_cast<int>(s)]; }

  // Stage 1, updateKinematics(): poses.
  std::vector<Transform> T_parent_link;  ///< tree parent frame -> link frame (base: identity)
  std::vector<Transform> T_world_link;   ///< link frame -> inertial frame
  std::vector<Vec3> joint_axis_world;    ///< tree-direction joint axis, inertial frame
  std::vector<Vec3> joint_point_world;   ///< a point on the joint axis, inertial frame [m]

  // Stage 2, updateVelocities(): twists.
  std::vector<Vec6> nu_link;           ///< body twist of each link, link frame
  std::vector<Vec6> nu_rel_link;       ///< body twist relative to the current, link frame
  std::vector<Vec6> nu_dot_bias_link;  ///< J_dot_i zeta: body acceleration at zeta_dot = 0

  // Scratch of the recursive algorithms.
  std::vector<Mat6> composite_inertia;  ///< CRBA composite inertia, link frame
  std::vector<Vec6> link_wrench;        ///< wrench accumulated on each link, link frame
  /// computeNonlinearLinkWrenches: each link's Kirchhoff terms at the velocity-product
  /// acceleration, drag and restoring, link frame (ABA's bias wrenches, RNEA's at zeta_dot = 0)
  std::vector<Vec6> bias_link_wrench;
  std::vector<Vec6> restoring_link_wrench;  ///< computeRestoringForce: gravity and buoyancy
  std::vector<Vec6> link_accel;           ///< body accelerations (inverse and ABA forward dynamics)
  std::vector<Mat6> articulated_inertia;  ///< ABA: articulated-body inertia, link frame
  std::vector<Vec6> articulated_bias;     ///< ABA: articulated bias wrench, link frame
  std::vector<Vec6> articulated_U;        ///< ABA, per joint: U = I^A S
  VecX articulated_D_inv;                 ///< ABA, per joint: 1 / (S^T U)
  VecX articulated_u;                     ///< ABA, per joint: tau_j - S^T p^A

  // Results.
  MatX mass_matrix;       ///< M(q), dim nv x nv
  VecX bias_force;        ///< C(q, zeta) zeta
  VecX drag_force;        ///< D(q, zeta) zeta
  VecX restoring_force;   ///< g(q, R)
  VecX nonlinear_force;   ///< C zeta + D zeta + g
  MatX actuation_matrix;  ///< B(q), dim nv x (thrusters + joints)
  VecX rhs;               ///< scratch for forward dynamics
  MatX mass_cholesky;     ///< lower triangle: Cholesky factor L of M (forward dynamics)

 private:
  bool sameConfiguration(const Configuration& config) const {
    const VecX& q = config.joint_angles_rad;
    return q.size() == config_.joint_angles_rad.size() &&
           workspace_detail::sameBits(config.p_world_base_m.data(), config_.p_world_base_m.data(),
                                      3) &&
           workspace_detail::sameBits(config.q_world_base.coeffs().data(),
                                      config_.q_world_base.coeffs().data(), 4) &&
           workspace_detail::sameBits(q.data(), config_.joint_angles_rad.data(), q.size());
  }
  // A new state: copied, and a new generation (out of line: once per state).
  void assignConfiguration(const Configuration& config);
  void assignVelocity(const Eigen::Ref<const VecX>& zeta);

  Configuration config_;
  VecX zeta_;
  // Generations of the state: a change of the inputs takes a new number from generation_.
  // They start at 1 and the stamps at 0: nothing is current before it is computed.
  std::uint64_t generation_ = 1;
  std::uint64_t config_generation_ = 1;            ///< the configuration's
  std::uint64_t state_generation_ = 1;             ///< the configuration's and the velocity's
  std::array<std::uint64_t, kNumStages> stamp_{};  ///< the generation each stage is computed at
  std::array<std::uint64_t, kNumStages> count_{};
};

}  // namespace aiauv
