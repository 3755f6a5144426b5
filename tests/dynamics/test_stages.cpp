// Stage stamps of DynamicsWorkspace (dynamics/stages.hpp): a stage is computed for the state
// written into the workspace, after the earlier stages it requires, and reused as long as not
// one bit of the inputs it depends on changes; whatever computes a stage stamps it, so the
// stamps tell any reader which stages belong to the current state.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "aiauv/actuation/stages.hpp"
#include "aiauv/actuation/thruster_map.hpp"
#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/mass_matrix.hpp"
#include "aiauv/dynamics/stages.hpp"
#include "support/test_robots.hpp"

namespace aiauv {
namespace {

constexpr Stage kAll[] = {Stage::kKinematics,   Stage::kVelocities, Stage::kRestoringWrenches,
                          Stage::kBiasWrenches, Stage::kMassMatrix, Stage::kActuationMatrix};
const StageSet kAllStages{Stage::kKinematics,   Stage::kVelocities, Stage::kRestoringWrenches,
                          Stage::kBiasWrenches, Stage::kMassMatrix, Stage::kActuationMatrix};

using Counts = std::array<std::uint64_t, kNumStages>;
Counts counts(const DynamicsWorkspace& ws) {
  Counts c{};
  for (Stage s : kAll)
    c[static_cast<int>(s)] = ws.computations(s);
  return c;
}
/// How often each stage was computed between two counts.
Counts delta(const Counts& before, const Counts& after) {
  Counts d{};
  for (int k = 0; k < kNumStages; ++k)
    d[k] = after[k] - before[k];
  return d;
}

/// Every stage's values in ws equal those a fresh workspace computes for ws's state, to the bit.
void expectStagesOfTheState(const RobotModel& model, const DynamicsWorkspace& ws) {
  DynamicsWorkspace fresh(model);
  updateKinematics(model, fresh, ws.configuration());
  updateVelocities(model, fresh, ws.velocity());
  computeRestoringForce(model, fresh);
  computeNonlinearLinkWrenches(model, fresh);
  computeMassMatrix(model, fresh);
  computeActuationMatrix(model, fresh);
  for (int i = 0; i < model.numLinks(); ++i) {
    EXPECT_EQ(ws.T_world_link[i].R, fresh.T_world_link[i].R) << "link " << i;
    EXPECT_EQ(ws.T_world_link[i].p, fresh.T_world_link[i].p) << "link " << i;
    EXPECT_EQ(ws.nu_link[i], fresh.nu_link[i]) << "link " << i;
    EXPECT_EQ(ws.nu_rel_link[i], fresh.nu_rel_link[i]) << "link " << i;
    EXPECT_EQ(ws.restoring_link_wrench[i], fresh.restoring_link_wrench[i]) << "link " << i;
    EXPECT_EQ(ws.bias_link_wrench[i], fresh.bias_link_wrench[i]) << "link " << i;
  }
  EXPECT_EQ(ws.restoring_force, fresh.restoring_force);
  EXPECT_EQ(ws.mass_matrix, fresh.mass_matrix);
  EXPECT_EQ(ws.actuation_matrix, fresh.actuation_matrix);
}

class DynamicsStages : public ::testing::Test {
 protected:
  DynamicsStages() : model_(test::eelumeWithOffsets()), ws_(model_), rng_(11) {
    state_ = test::randomState(model_, rng_, 1.0);
  }
  RobotModel model_;
  DynamicsWorkspace ws_;
  std::mt19937 rng_;
  PlantState state_;
};

TEST_F(DynamicsStages, NothingIsCurrentBeforeItIsComputed) {
  for (Stage s : kAll)
    EXPECT_FALSE(ws_.isCurrent(s)) << stageName(s);
  // Writing the state the workspace starts from (zero) computes nothing either.
  ws_.setState(PlantState::zero(model_));
  for (Stage s : kAll)
    EXPECT_FALSE(ws_.isCurrent(s)) << stageName(s);
}

TEST_F(DynamicsStages, AStageComputesItsPrerequisitesFirstAndIsReusedWhileNothingChanges) {
  ws_.setState(state_);
  const Counts c0 = counts(ws_);
  ensure(model_, ws_, Stage::kBiasWrenches);
  EXPECT_EQ(delta(c0, counts(ws_)), (Counts{1, 1, 0, 1, 0, 0}));
  // Asked again, and after writing the same state again (another object, the same bits).
  const PlantState copy = state_;
  ws_.setState(copy);
  ensureStages(model_, ws_, kAllStages);
  EXPECT_EQ(delta(c0, counts(ws_)), (Counts{1, 1, 1, 1, 1, 1}));
  ensureStages(model_, ws_, kAllStages);
  ws_.setState(copy);
  ensureStages(model_, ws_, kAllStages);
  EXPECT_EQ(delta(c0, counts(ws_)), (Counts{1, 1, 1, 1, 1, 1}));
  for (Stage s : kAll)
    EXPECT_TRUE(ws_.isCurrent(s)) << stageName(s);
  expectStagesOfTheState(model_, ws_);
}

TEST_F(DynamicsStages, AnyChangedBitOfTheConfigurationMakesEveryStageStale) {
  // Each coordinate of the configuration moved by one ulp, and a zero turned into -0.
  std::vector<PlantState> moved;
  for (int k = 0; k < 3; ++k) {
    moved.push_back(state_);
    double& p = moved.back().config.p_world_base_m[k];
    p = std::nextafter(p, 1e9);
  }
  for (int k = 0; k < 4; ++k) {
    moved.push_back(state_);
    double& q = moved.back().config.q_world_base.coeffs()[k];
    q = std::nextafter(q, 1e9);
  }
  for (int j = 0; j < model_.numJoints(); ++j) {
    moved.push_back(state_);
    double& q = moved.back().config.joint_angles_rad[j];
    q = std::nextafter(q, -1e9);
  }
  PlantState zero = state_;
  zero.config.joint_angles_rad[3] = 0.0;
  moved.push_back(zero);
  zero.config.joint_angles_rad[3] = -0.0;
  moved.push_back(zero);
  ws_.setState(state_);
  ensureStages(model_, ws_, kAllStages);
  for (size_t n = 0; n < moved.size(); ++n) {
    ws_.setState(moved[n]);
    for (Stage s : kAll)
      EXPECT_FALSE(ws_.isCurrent(s)) << stageName(s) << ", case " << n;
    const Counts c0 = counts(ws_);
    ensureStages(model_, ws_, kAllStages);
    EXPECT_EQ(delta(c0, counts(ws_)), (Counts{1, 1, 1, 1, 1, 1})) << "case " << n;
    expectStagesOfTheState(model_, ws_);
  }
}

TEST_F(DynamicsStages, AVelocityChangeLeavesTheConfigurationStagesCurrent) {
  ws_.setState(state_);
  ensureStages(model_, ws_, kAllStages);
  for (int k = 0; k < model_.numVelocities(); ++k) {
    VecX zeta = ws_.velocity();
    zeta[k] = std::nextafter(zeta[k], 1e9);
    ws_.setVelocity(zeta);
    EXPECT_TRUE(ws_.isCurrent(Stage::kKinematics));
    EXPECT_TRUE(ws_.isCurrent(Stage::kRestoringWrenches));
    EXPECT_TRUE(ws_.isCurrent(Stage::kMassMatrix));
    EXPECT_TRUE(ws_.isCurrent(Stage::kActuationMatrix));
    EXPECT_FALSE(ws_.isCurrent(Stage::kVelocities)) << "component " << k;
    EXPECT_FALSE(ws_.isCurrent(Stage::kBiasWrenches)) << "component " << k;
    const Counts c0 = counts(ws_);
    ensureStages(model_, ws_, kAllStages);
    // The bias wrenches take the current restoring wrenches: those are not computed again.
    EXPECT_EQ(delta(c0, counts(ws_)), (Counts{0, 1, 0, 1, 0, 0})) << "component " << k;
    expectStagesOfTheState(model_, ws_);
  }
}

TEST_F(DynamicsStages, TheStageFunctionsStampWhatTheyComputeAndNothingElse) {
  // updateKinematics and updateVelocities write the state they are given.
  updateKinematics(model_, ws_, state_.config);
  updateVelocities(model_, ws_, state_.zeta);
  EXPECT_EQ(ws_.configuration().joint_angles_rad, state_.config.joint_angles_rad);
  EXPECT_EQ(ws_.velocity(), state_.zeta);
  EXPECT_TRUE(ws_.isCurrent(Stage::kKinematics));
  EXPECT_TRUE(ws_.isCurrent(Stage::kVelocities));
  EXPECT_FALSE(ws_.isCurrent(Stage::kRestoringWrenches));
  // A stage computed from stale prerequisites (the poses of the former configuration) is not
  // stamped current, and ensure then computes it again from current ones.
  PlantState other = test::randomState(model_, rng_, 1.0);
  ws_.setConfiguration(other.config);
  computeRestoringForce(model_, ws_);
  computeActuationMatrix(model_, ws_);
  EXPECT_FALSE(ws_.isCurrent(Stage::kRestoringWrenches));
  EXPECT_FALSE(ws_.isCurrent(Stage::kActuationMatrix));
  ws_.setVelocity(other.zeta);
  ensureStages(model_, ws_, kAllStages);
  expectStagesOfTheState(model_, ws_);
}

TEST_F(DynamicsStages, TheActuationMatrixIsTheActuationLayersStage) {
  ws_.setState(state_);
  EXPECT_THROW(computeStage(model_, ws_, Stage::kActuationMatrix), std::invalid_argument);
  const Counts c0 = counts(ws_);
  ensureActuationMatrix(model_, ws_);
  ensureStages(model_, ws_, {Stage::kActuationMatrix});
  EXPECT_EQ(delta(c0, counts(ws_)), (Counts{1, 0, 0, 0, 0, 1}));
  EXPECT_TRUE(ws_.isCurrent(Stage::kActuationMatrix));
}

TEST_F(DynamicsStages, ACopiedWorkspaceKeepsItsStagesAndGoesItsOwnWay) {
  ws_.setState(state_);
  ensureStages(model_, ws_, kAllStages);
  DynamicsWorkspace copy = ws_;
  for (Stage s : kAll)
    EXPECT_TRUE(copy.isCurrent(s)) << stageName(s);
  copy.setState(test::randomState(model_, rng_, 1.0));
  for (Stage s : kAll)
    EXPECT_FALSE(copy.isCurrent(s)) << stageName(s);
  for (Stage s : kAll)
    EXPECT_TRUE(ws_.isCurrent(s)) << stageName(s);
  ensureStages(model_, copy, kAllStages);
  expectStagesOfTheState(model_, copy);
}

TEST(StageOrder, EveryPrerequisiteComesEarlier) {
  for (Stage s : kAll) {
    for (Stage p : kAll) {
      if (stagePrerequisites(s).contains(p)) {
        EXPECT_LT(static_cast<int>(p), static_cast<int>(s))
            << stageName(s) << " needs " << stageName(p);
      }
    }
  }
  // A stage of the configuration does not require the velocities.
  for (Stage s : kAll) {
    if (!stageReadsVelocity(s)) {
      EXPECT_FALSE(stagePrerequisites(s).contains(Stage::kVelocities)) << stageName(s);
    }
  }
}

}  // namespace
}  // namespace aiauv
