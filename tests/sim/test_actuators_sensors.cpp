// First-order thruster dynamics and measurement noise (sim/closed_loop.hpp,
// sim/measurement_noise.hpp), off in the paper's scenarios: the thrust lag against its closed
// form, saturation before the lag, the noise generator's statistics and determinism, and the
// scenario keys with their errors.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "aiauv/io/hdf5_reader.hpp"
#include "aiauv/io/input_error.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/app/scenario_runner.hpp"
#include "aiauv/sim/measurement_noise.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

// Thruster 4 and 5 commanded at t = 0 (the open-loop step): 20 N and 150 N (over the 100 N
// limit); thrusters 1-3 have a time constant, the rest none.
std::string lagScenario(const std::string& time_constants) {
  return R"(robot: robots/eelume_table1.yaml
duration_s: 2
integrator: {method: rk4, step_s: 1.0e-3}
output: {rate_hz: 100, links: false}
actuator_dynamics: {thruster_time_constant_s: )" +
         time_constants + R"(}
open_loop:
  thrust_n:
    - {time_s: 0, value: [20, -150, 40, 20, 150, 0, 0]}
)";
}

TEST(ThrusterDynamics, FirstOrderLagMatchesTheClosedFormAndSaturatesFirst) {
  TempDir dir;
  const Scenario sc = loadScenario(dir.write("s.yaml", lagScenario("[0.5, 0.5, 0.25, 0, 0, 0, 0]")));
  RunOptions options;
  options.output_path = dir.file("out.h5");
  ASSERT_EQ(runScenario(sc, options).run.status, RunStatus::kCompleted);
  const Hdf5Reader f(options.output_path);
  const Hdf5Array t = f.readDoubles("/time"), thrust = f.readDoubles("/actuators/thrust");
  const Hdf5Array command = f.readDoubles("/actuators/thrust_command");
  const double target[] = {20.0, -100.0, 40.0, 20.0, 100.0};  // saturated commands
  const double tau[] = {0.5, 0.5, 0.25, 0.0, 0.0};
  double worst = 0.0;
  for (std::int64_t r = 0; r < t.shape[0]; ++r) {
    const double time = t.at({r});
    for (int i = 0; i < 5; ++i) {
      const double expected =
          tau[i] > 0.0 ? target[i] * (1.0 - std::exp(-time / tau[i])) : target[i];
      worst = std::max(worst, std::abs(thrust.at({r, i}) - expected));
      EXPECT_LE(std::abs(thrust.at({r, i})), 100.0);
    }
    EXPECT_DOUBLE_EQ(command.at({r, 1}), -150.0);  // the command itself is recorded unclipped
  }
  EXPECT_LT(worst, 1e-9);  // RK4 at h = 1e-3 on exp(-t/0.25): ~1e-12 relative
  // Halfway to the target after T ln 2: the lag really acts.
  const std::int64_t row = 35;  // t = 0.35 s ~ 0.5 ln 2
  EXPECT_NEAR(thrust.at({row, 0}), 20.0 * (1.0 - std::exp(-0.7)), 1e-9);
}

TEST(ThrusterDynamics, ScalarTimeConstantAndBadValues) {
  TempDir dir;
  EXPECT_NO_THROW(loadScenario(dir.write("a.yaml", lagScenario("0.1"))));
  const auto error_of = [&](const std::string& tc) {
    try {
      loadScenario(dir.write("b.yaml", lagScenario(tc)));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("-0.1").find("actuator_dynamics.thruster_time_constant_s"), std::string::npos);
  EXPECT_NE(error_of("[0.1, 0.2]").find("expected 7 values"), std::string::npos);
  EXPECT_NE(error_of("[0.1, 0.1, 0.1, 0.1, 0.1, 0.1, -1]").find(">= 0"), std::string::npos);
}

TEST(MeasurementNoise, GeneratorIsStandardNormalAndDeterministic) {
  constexpr int kDraws = 200000;
  double sum = 0.0, sum2 = 0.0, sum4 = 0.0;
  int beyond_2sigma = 0;
  for (int k = 0; k < kDraws; ++k) {
    const double x = standardNormal(7, static_cast<std::uint64_t>(k));
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
    beyond_2sigma += std::abs(x) > 2.0 ? 1 : 0;
  }
  const double mean = sum / kDraws, var = sum2 / kDraws - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.01);  // 4.5 standard errors
  EXPECT_NEAR(var, 1.0, 0.015);
  EXPECT_NEAR(sum4 / kDraws, 3.0, 0.1);  // normal kurtosis
  EXPECT_NEAR(static_cast<double>(beyond_2sigma) / kDraws, 0.0455, 0.003);
  // A pure function of (seed, k): the same in any order, different across seeds and counters.
  EXPECT_EQ(standardNormal(7, 123), standardNormal(7, 123));
  EXPECT_NE(standardNormal(7, 123), standardNormal(8, 123));
  std::set<double> distinct;
  for (std::uint64_t k = 0; k < 1000; ++k)
    distinct.insert(standardNormal(1, k));
  EXPECT_EQ(distinct.size(), 1000u);
}

TEST(MeasurementNoise, PerturbsEveryChannelWithItsOwnSigmaAndKeepsTheQuaternionUnit) {
  const RobotModel model = loadRobotModel(table1RobotPath());
  MeasurementNoiseConfig noise;
  noise.position_m = 0.01;
  noise.orientation_rad = 0.002;
  noise.joint_angle_rad = 0.001;
  noise.linear_velocity_m_s = 0.05;
  noise.joint_rate_rad_s = 0.003;  // angular velocity left exact
  const PlantState exact = PlantState::zero(model);
  double sq_position = 0.0, sq_angle = 0.0, sq_joint = 0.0, sq_velocity = 0.0;
  constexpr int kSamples = 4000;
  for (int k = 0; k < kSamples; ++k) {
    PlantState s = exact;
    addMeasurementNoise(noise, static_cast<std::uint64_t>(k), s);
    EXPECT_NEAR(s.config.q_world_base.norm(), 1.0, 1e-14);
    EXPECT_EQ(s.zeta.segment<3>(3), Vec3::Zero());
    sq_position += s.config.p_world_base_m.squaredNorm() / 3.0;
    sq_angle += std::pow(2.0 * std::asin(s.config.q_world_base.vec().norm()), 2) / 3.0;
    sq_joint += s.config.joint_angles_rad.squaredNorm() / 8.0;
    sq_velocity += s.zeta.head<3>().squaredNorm() / 3.0;
  }
  EXPECT_NEAR(std::sqrt(sq_position / kSamples), 0.01, 0.0005);
  EXPECT_NEAR(std::sqrt(sq_angle / kSamples), 0.002, 0.0001);
  EXPECT_NEAR(std::sqrt(sq_joint / kSamples), 0.001, 0.00005);
  EXPECT_NEAR(std::sqrt(sq_velocity / kSamples), 0.05, 0.0025);
}

std::string noisyScenario(const std::string& timing, const std::string& seed) {
  return R"(robot: robots/eelume_table1.yaml
duration_s: 3
integrator: {method: rk4, step_s: 2.0e-4}
control_timing: )" +
         timing + R"(
measurement_noise: {position_m: 0.005, orientation_rad: 0.001, joint_angle_rad: 0.001,
                    linear_velocity_m_s: 0.002, angular_velocity_rad_s: 0.002,
                    joint_rate_rad_s: 0.002, seed: )" +
         seed + R"(}
output: {rate_hz: 10, links: false}
controller: controllers/smc.yaml
kinematic_control:
  coordinate_link: link5
  tasks:
    - {name: centre_pose, type: link_pose, link: link5, gain: [0.5, 0.5, 0.5, 0.1, 0.5, 0.5], priority: 1,
       setpoints: [{time_s: 0, value: [1.51, 0.05, 0, 0, 0, 0]}]}
)";
}

TEST(MeasurementNoise, SampledRunsAreReproducibleAndSeedDependent) {
  TempDir dir;
  const auto run = [&](const std::string& seed, const std::string& name) {
    const Scenario sc = loadScenario(
        dir.write(name + ".yaml", noisyScenario("{mode: sampled, rate_hz: 5000}", seed)));
    RunOptions options;
    options.output_path = dir.file(name + ".h5");
    EXPECT_EQ(runScenario(sc, options).run.status, RunStatus::kCompleted);
    return Hdf5Reader(options.output_path).readDoubles("/tasks/centre_pose/error").data;
  };
  const std::vector<double> a = run("3", "a"), b = run("3", "b"), c = run("4", "c");
  EXPECT_EQ(a, b);
  double differ = 0.0, final_error = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
    differ = std::max(differ, std::abs(a[i] - c[i]));
  for (size_t i = a.size() - 6; i < a.size(); ++i)
    final_error = std::max(final_error, std::abs(a[i]));
  EXPECT_GT(differ, 1e-5);       // the noise reaches the controller
  EXPECT_LT(final_error, 0.05);  // and the loop still converges, to the noise level
}

TEST(MeasurementNoise, NeedsSampledControl) {
  TempDir dir;
  try {
    loadScenario(dir.write("s.yaml", noisyScenario("{mode: continuous}", "1")));
    FAIL() << "accepted noise with continuous control";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("s.yaml:5: measurement_noise"), std::string::npos) << what;
    EXPECT_NE(what.find("sampled"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace aiauv::test
