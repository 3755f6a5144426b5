// Schedules (step and linear interpolation, breakpoints) and exact event handling by the run
// loop: the integrator stops on every breakpoint, control sample and output sample.
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "aiauv/io/robot_loader.hpp"
#include "aiauv/model/robot_model.hpp"
#include "aiauv/sim/closed_loop.hpp"
#include "aiauv/sim/integrator.hpp"
#include "aiauv/sim/open_loop_control.hpp"
#include "aiauv/sim/recorder.hpp"
#include "aiauv/sim/run_loop.hpp"
#include "aiauv/system/schedule.hpp"
#include "support/sim_support.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

VecX vec(std::initializer_list<double> values) {
  VecX v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values)
    v[i++] = x;
  return v;
}

double at(const Schedule& s, double t, int i = 0) {
  VecX out(s.dimension());
  s.evaluate(t, out);
  return out[i];
}

TEST(SimSchedule, StepHoldsEachValueUntilTheNextKnot) {
  const Schedule s({{0.5, vec({1, 10})}, {1.0, vec({2, 20})}, {2.0, vec({3, 30})}},
                   Interpolation::kStep, 2);
  EXPECT_EQ(s.dimension(), 2);
  EXPECT_FALSE(s.empty());
  EXPECT_EQ(at(s, -1.0), 1.0);  // before the first knot: the first value
  EXPECT_EQ(at(s, 0.0), 1.0);
  EXPECT_EQ(at(s, 0.5), 1.0);
  EXPECT_EQ(at(s, 0.99), 1.0);
  EXPECT_EQ(at(s, 1.0), 2.0);  // right-continuous: the new value from the knot on
  EXPECT_EQ(at(s, std::nextafter(1.0, 0.0)), 1.0);
  EXPECT_EQ(at(s, 1.5, 1), 20.0);
  EXPECT_EQ(at(s, 2.0, 1), 30.0);
  EXPECT_EQ(at(s, 100.0, 1), 30.0);  // after the last knot: the last value
}

TEST(SimSchedule, LinearInterpolatesBetweenKnots) {
  const Schedule s({{1.0, vec({0, 4})}, {3.0, vec({2, 0})}, {4.0, vec({2, 1})}},
                   Interpolation::kLinear, 2);
  EXPECT_EQ(at(s, 0.0), 0.0);
  EXPECT_EQ(at(s, 0.0, 1), 4.0);
  EXPECT_DOUBLE_EQ(at(s, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(at(s, 2.0, 1), 2.0);
  EXPECT_DOUBLE_EQ(at(s, 2.5), 1.5);
  EXPECT_DOUBLE_EQ(at(s, 3.0), 2.0);
  EXPECT_DOUBLE_EQ(at(s, 3.5, 1), 0.5);
  EXPECT_EQ(at(s, 4.0, 1), 1.0);
  EXPECT_EQ(at(s, 9.0, 1), 1.0);
}

// Schedule::rate is the right derivative: the slope of the segment that starts at or before t,
// zero outside the knots and for steps; checked against a one-sided difference inside segments.
TEST(SimSchedule, RateIsTheSlopeFromTheRight) {
  const Schedule s({{1.0, vec({0, 4})}, {3.0, vec({2, 0})}, {4.0, vec({2, 1})}},
                   Interpolation::kLinear, 2);
  VecX r(2);
  const auto rate = [&](double t) {
    s.rate(t, r);
    return r;
  };
  EXPECT_EQ(rate(0.5), VecX::Zero(2));    // before the first knot: constant
  EXPECT_EQ(rate(1.0), vec({1.0, -2.0}));  // at a knot: the segment it starts
  EXPECT_EQ(rate(2.9), vec({1.0, -2.0}));
  EXPECT_EQ(rate(3.0), vec({0.0, 1.0}));
  EXPECT_EQ(rate(4.0), VecX::Zero(2));  // after the last knot
  for (double t : {1.3, 2.2, 3.6}) {
    const double h = 1e-3;
    EXPECT_NEAR(rate(t)[1], (at(s, t + h, 1) - at(s, t, 1)) / h, 1e-9) << t;
  }
  const Schedule step({{0.5, vec({1, 10})}, {1.0, vec({2, 20})}}, Interpolation::kStep, 2);
  for (double t : {0.0, 0.5, 0.7, 1.0, 3.0}) {
    step.rate(t, r);
    EXPECT_EQ(r, VecX::Zero(2)) << t;
  }
}

TEST(SimSchedule, BreakpointsAreTheKnotTimes) {
  const std::vector<ScheduleKnot> knots{{0.0, vec({1})}, {0.3337, vec({2})}, {1.25, vec({0})}};
  for (Interpolation i : {Interpolation::kStep, Interpolation::kLinear}) {
    const Schedule s(knots, i, 1);
    EXPECT_EQ(s.breakpoints(), (std::vector<double>{0.0, 0.3337, 1.25}));
  }
}

TEST(SimSchedule, EmptyScheduleIsZeroWithoutBreakpoints) {
  const Schedule s({}, Interpolation::kStep, 3);
  EXPECT_TRUE(s.empty());
  EXPECT_TRUE(s.breakpoints().empty());
  VecX out = VecX::Constant(3, 7.0);
  s.evaluate(1.0, out);
  EXPECT_EQ(out, VecX::Zero(3));
}

TEST(SimSchedule, RejectsBadKnots) {
  EXPECT_THROW(Schedule({{0.0, vec({1, 2})}}, Interpolation::kStep, 3), std::invalid_argument);
  EXPECT_THROW(Schedule({{1.0, vec({1})}, {1.0, vec({2})}}, Interpolation::kStep, 1),
               std::invalid_argument);
  EXPECT_THROW(Schedule({{1.0, vec({1})}, {0.5, vec({2})}}, Interpolation::kLinear, 1),
               std::invalid_argument);
}

TEST(SimSchedule, OpenLoopEventsAreTheUnionOfAllBreakpoints) {
  const RobotModel model(eelumeTable1());
  OpenLoopConfig c;
  c.thrust_n = Schedule({{0.0, VecX::Zero(7)}, {0.5, VecX::Ones(7)}, {2.0, VecX::Zero(7)}},
                        Interpolation::kStep, 7);
  c.joint_torque_nm =
      Schedule({{0.5, VecX::Zero(8)}, {1.0, VecX::Ones(8)}}, Interpolation::kLinear, 8);
  const OpenLoopControl control(model, c);
  EXPECT_EQ(control.eventTimes(), (std::vector<double>{0.0, 0.5, 1.0, 2.0}));
}

// ---- the run loop stops on events --------------------------------------------------------

/// Wraps an integrator and records every reset and every target time.
class SpyIntegrator final : public Integrator {
 public:
  explicit SpyIntegrator(std::unique_ptr<Integrator> inner) : inner_(std::move(inner)) {}
  void reset(double t0, const VecX& x0) override {
    resets.push_back(t0);
    inner_->reset(t0, x0);
  }
  void advanceTo(double t_end, VecX& x) override {
    targets.push_back(t_end);
    inner_->advanceTo(t_end, x);
  }
  double time() const override { return inner_->time(); }
  const IntegratorStats& stats() const override { return inner_->stats(); }
  std::string name() const override { return inner_->name(); }

  std::vector<double> resets, targets;

 private:
  std::unique_ptr<Integrator> inner_;
};

bool contains(const std::vector<double>& v, double x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

struct RunRecord {
  RunResult result;
  MemorySink sink;
  std::vector<double> resets, targets;
};

/// Runs `control` on `model` from rest for duration_s with RK4 (step h) or CVODE.
void runOpenLoop(const RobotModel& model, ControlSystem& control, double duration_s,
                 double output_rate_hz, bool cvode, double h, RunRecord& out,
                 const PlantState* initial = nullptr, bool sampled = false,
                 double control_rate_hz = 1000.0) {
  ClosedLoop loop(model, control);
  OdeRhs rhs = [&loop](double t, const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> xd) {
    loop.rhs(t, x, xd);
  };
  std::unique_ptr<Integrator> inner;
  if (cvode) {
    CvodeSettings cs;
    cs.rtol = 1e-10;
    cs.atol = 1e-12;
    inner = makeCvodeIntegrator(rhs, loop.stateSize(), cs);
  } else {
    inner = makeRk4Integrator(rhs, loop.stateSize(), h);
  }
  SpyIntegrator spy(std::move(inner));
  Recorder recorder(model, control, out.sink, RecorderOptions{false, 30.0, {}});
  recorder.declare();
  RunSettings rs;
  rs.duration_s = duration_s;
  rs.output_rate_hz = output_rate_hz;
  rs.sampled_control = sampled;
  rs.control_rate_hz = control_rate_hz;
  out.result = runClosedLoop(loop, spy, recorder, initial ? *initial : PlantState::zero(model), rs);
  out.resets = spy.resets;
  out.targets = spy.targets;
}

/// `value` [N] on the thrusters `indices` of the Table 1 robot's seven, zero on the others.
VecX thrusts(std::initializer_list<int> indices, double value) {
  VecX u = VecX::Zero(7);
  for (int i : indices)
    u[i] = value;
  return u;
}

/// Open-loop thrusts of the Table 1 robot: zero, then `on` from t_step on.
OpenLoopConfig thrustStep(double t_step, const VecX& on) {
  OpenLoopConfig c;
  c.thrust_n = Schedule({{0.0, VecX::Zero(7)}, {t_step, on}}, Interpolation::kStep, 7);
  return c;
}

TEST(SimEvents, ThrustStepBetweenOutputSamplesIsHitExactly) {
  // Table 1 robot, both surge thrusters step from 0 to 20 N at t = 0.3337 s; output at 10 Hz.
  const RobotModel model(loadRobotDescription(table1RobotPath()));
  const OpenLoopConfig c = thrustStep(0.3337, thrusts({3, 4}, 20.0));
  OpenLoopControl control(model, c);
  RunRecord run;
  runOpenLoop(model, control, 1.0, 10.0, false, 0.01, run);
  ASSERT_EQ(run.result.status, RunStatus::kCompleted) << run.result.message;
  EXPECT_EQ(run.result.end_time_s, 1.0);

  // The integrator was stopped at the step and restarted there.
  EXPECT_TRUE(contains(run.targets, 0.3337));
  EXPECT_TRUE(contains(run.resets, 0.3337));
  // Targets: the output grid plus the event, strictly increasing, nothing else.
  std::vector<double> expected;
  for (int k = 1; k <= 10; ++k)
    expected.push_back(k / 10.0);
  expected.insert(expected.begin() + 3, 0.3337);
  EXPECT_EQ(run.targets, expected);

  // Samples only on the output grid; the recorded thrust changes between 0.3 and 0.4.
  const auto& time = run.sink.series("/time");
  const auto& thrust = run.sink.series("/actuators/thrust");
  const auto& command = run.sink.series("/actuators/thrust_command");
  ASSERT_EQ(time.samples(), 11);
  for (long k = 0; k <= 10; ++k) {
    EXPECT_EQ(time.at(k), static_cast<double>(k) / 10.0);
    const double expected_thrust = k <= 3 ? 0.0 : 20.0;
    EXPECT_EQ(thrust.at(k, 3), expected_thrust) << "t = " << time.at(k);
    EXPECT_EQ(command.at(k, 4), expected_thrust) << "t = " << time.at(k);
  }
  // Nothing moved before the step.
  const auto& velocity = run.sink.series("/velocity");
  for (int i = 0; i < 14; ++i)
    EXPECT_EQ(velocity.at(3, i), 0.0);
  EXPECT_GT(velocity.at(4, 0), 0.0);
}

class SimEventsCylinder : public ::testing::TestWithParam<bool> {
 protected:
  static constexpr double kForce = 25.0;     ///< surge force [N]
  static constexpr double kSwitch = 0.3337;  ///< when it is reached [s], off the RK4 grid

  /// Runs the drag-free cylinder (0.8 m long, radius 0.09 m) from rest for 1 s under a surge
  /// force going from 0 at t = 0 to kForce at kSwitch by `interpolation` and held, with RK4
  /// (h = 0.01 s) or CVODE (the parameter); returns the surge acceleration under kForce.
  double runUnderSurgeForce(Interpolation interpolation, RunRecord& run) const {
    const RobotDescription d = withoutDrag(singleCylinder(0.8, 0.09));
    const RobotModel model(d);
    const double rho = model.fluid().density_kg_m3, r = 0.09, l = 0.8;
    OpenLoopConfig c;
    VecX tau = VecX::Zero(6);
    tau[0] = kForce;
    c.generalized_force = Schedule({{0.0, VecX::Zero(6)}, {kSwitch, tau}}, interpolation, 6);
    OpenLoopControl control(model, c);
    runOpenLoop(model, control, 1.0, 10.0, GetParam(), 0.01, run);
    return kForce /
           (model.link(0).mass_kg + d.hydrodynamics.added_mass_ratio_surge * rho * M_PI * r * r *
                                        l * d.hydrodynamics.added_mass_coefficient);
  }
  double tolerance() const { return GetParam() ? 1e-8 : 1e-12; }
};

TEST_P(SimEventsCylinder, StepForceGivesTheExactPiecewiseSolution) {
  // At rest until the force steps on at t_e = kSwitch: u(t) = a (t - t_e)^+,
  // x(t) = a ((t - t_e)^+)^2 / 2. Integrated in segments that end on t_e, RK4 (h = 0.01,
  // off-grid) is exact on each polynomial piece; a step straddling t_e or a stage at t_e seeing
  // the force would be off by O(h a).
  RunRecord run;
  const double a = runUnderSurgeForce(Interpolation::kStep, run), te = kSwitch, F = kForce;
  ASSERT_EQ(run.result.status, RunStatus::kCompleted) << run.result.message;
  const double tol = tolerance();
  const auto& time = run.sink.series("/time");
  const auto& velocity = run.sink.series("/velocity");
  const auto& position = run.sink.series("/base/position");
  const auto& applied = run.sink.series("/control/tau_applied");
  for (long k = 0; k < time.samples(); ++k) {
    const double t = time.at(k), dt = std::max(0.0, t - te);
    EXPECT_NEAR(velocity.at(k, 0), a * dt, tol) << "t = " << t;
    EXPECT_NEAR(position.at(k, 0), 0.5 * a * dt * dt, tol) << "t = " << t;
    EXPECT_EQ(applied.at(k, 0), t < te ? 0.0 : F);
  }
}

TEST_P(SimEventsCylinder, LinearRampBreakpointIsHitExactly) {
  // The force ramps linearly from 0 at t = 0 to F at t_b = kSwitch, then stays (a slope
  // break). Each piece is a polynomial of degree <= 3 in t, integrated exactly by RK4 when the
  // integrator stops on t_b: u = a t^2 / (2 t_b) then a (t - t_b / 2).
  RunRecord run;
  const double a = runUnderSurgeForce(Interpolation::kLinear, run), tb = kSwitch;
  ASSERT_EQ(run.result.status, RunStatus::kCompleted) << run.result.message;
  EXPECT_TRUE(contains(run.targets, tb));
  const double tol = tolerance();
  const auto& time = run.sink.series("/time");
  const auto& velocity = run.sink.series("/velocity");
  const auto& position = run.sink.series("/base/position");
  for (long k = 0; k < time.samples(); ++k) {
    const double t = time.at(k);
    const double u = t < tb ? a * t * t / (2 * tb) : a * (t - tb / 2);
    const double x = t < tb ? a * t * t * t / (6 * tb) : a * (t * t / 2 - tb * t / 2 + tb * tb / 6);
    EXPECT_NEAR(velocity.at(k, 0), u, tol) << "t = " << t;
    EXPECT_NEAR(position.at(k, 0), x, tol) << "t = " << t;
  }
}

std::string integratorName(const ::testing::TestParamInfo<bool>& info) {
  return info.param ? "Cvode" : "Rk4";
}

INSTANTIATE_TEST_SUITE_P(Sim, SimEventsCylinder, ::testing::Bool(), integratorName);

TEST(SimEvents, StepOnAnOutputSampleIsRecordedWithTheNewValue) {
  const RobotModel model(loadRobotDescription(table1RobotPath()));
  const OpenLoopConfig c = thrustStep(0.5, thrusts({3}, 5.0));
  OpenLoopControl control(model, c);
  RunRecord run;
  runOpenLoop(model, control, 1.0, 10.0, false, 0.01, run);
  ASSERT_EQ(run.result.status, RunStatus::kCompleted);
  const auto& thrust = run.sink.series("/actuators/thrust");
  EXPECT_EQ(thrust.at(4, 3), 0.0);
  EXPECT_EQ(thrust.at(5, 3), 5.0);  // t = 0.5: the value from the step on
  // One boundary, not two: the event coincides with a sample.
  EXPECT_EQ(std::count(run.targets.begin(), run.targets.end(), 0.5), 1);
  EXPECT_EQ(run.targets.size(), 10u);
  EXPECT_TRUE(contains(run.resets, 0.5));
}

TEST(SimEvents, SampledControlStopsOnEveryControlSample) {
  // Zero-order hold at 30 Hz with output at 10 Hz: the integrator stops on k / 30 and k / 10.
  const RobotModel model(loadRobotDescription(table1RobotPath()));
  const OpenLoopConfig c = thrustStep(0.05, thrusts({3, 4}, 10.0));
  OpenLoopControl control(model, c);
  RunRecord run;
  runOpenLoop(model, control, 0.5, 10.0, false, 0.01, run, nullptr, true, 30.0);
  ASSERT_EQ(run.result.status, RunStatus::kCompleted) << run.result.message;
  for (int k = 1; k <= 15; ++k) {
    const double t = k / 30.0;
    const bool found = std::any_of(run.targets.begin(), run.targets.end(),
                                   [&](double x) { return std::abs(x - t) <= 1e-12; });
    EXPECT_TRUE(found) << "control sample " << t;
  }
  EXPECT_TRUE(std::is_sorted(run.targets.begin(), run.targets.end()));
  EXPECT_TRUE(std::adjacent_find(run.targets.begin(), run.targets.end()) == run.targets.end());
  // The step at 0.05 s is held until the next control sample (1/15 s): the thrust recorded at
  // 0.1 s is on, and the run still stopped at the event itself.
  EXPECT_TRUE(contains(run.targets, 0.05));
  EXPECT_EQ(run.sink.series("/actuators/thrust").at(1, 3), 10.0);
}

}  // namespace
}  // namespace aiauv::test
