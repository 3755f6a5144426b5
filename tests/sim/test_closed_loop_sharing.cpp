// The closed loop lends the plant's workspace to a dynamic controller on a model of the plant's
// content, so kinematics, the link wrenches (C+D+g per link, or the restoring ones) and B(q)
// of one state are computed once (issue 14, "no work done twice"). The loan must change no
// result: the right-hand side with and without it is bit-identical for every paper controller,
// also with a rescaled restoring term, whose n_hat the plant must not take over; and the loan
// is only made when it is exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>

#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/control/dynamic_control.hpp"
#include "aiauv/sim/closed_loop.hpp"
#include "app/controller_registry.hpp"
#include "support/closed_loop_support.hpp"
#include "support/sim_support.hpp"

namespace aiauv {
namespace {

using test::makeControl;
using test::paperScenario;
using test::randomStates;

/// With the loan the right-hand sides are the same to the bit.
void expectSameRhsWithAndWithoutLoan(Scenario sc) {
  const RobotModel plant(sc.robot), controller_model(sc.controller_robot);
  auto shared_control = makeControl(sc, plant, controller_model);
  auto own_control = makeControl(sc, plant, controller_model);
  ClosedLoopOptions off = sc.plant_options;
  off.share_controller_workspace = false;
  ClosedLoop shared(plant, *shared_control, sc.plant_options), own(plant, *own_control, off);
  ASSERT_TRUE(shared.sharesWorkspace());
  ASSERT_FALSE(own.sharesWorkspace());
  for (const auto& [t, x] : randomStates(shared, sc, 8, 7)) {
    VecX a(x.size()), b(x.size());
    shared.rhs(t, x, a);
    own.rhs(t, x, b);
    ASSERT_TRUE(a.allFinite());
    EXPECT_EQ(a, b) << "t = " << t << ", max |diff| " << (a - b).cwiseAbs().maxCoeff();
    // The recorded signals too (the controller's recordSignals reads the lent workspace).
    const auto& sa = shared.evaluateSignals(t, x);
    const auto& sb = own.evaluateSignals(t, x);
    EXPECT_EQ(sa.applied.tau, sb.applied.tau);
    EXPECT_EQ(sa.command.u, sb.command.u);
  }
}

TEST(ClosedLoopSharing, SmcRhsIsBitIdenticalWithTheLoan) {
  expectSameRhsWithAndWithoutLoan(paperScenario("fig2_smc"));
}
TEST(ClosedLoopSharing, GstaRhsIsBitIdenticalWithTheLoan) {
  expectSameRhsWithAndWithoutLoan(paperScenario("fig3_gsta"));
}
TEST(ClosedLoopSharing, PidRhsIsBitIdenticalWithTheLoan) {
  expectSameRhsWithAndWithoutLoan(paperScenario("fig4_pid"));
}
// Feedback linearisation's inverse dynamics leaves the bias link wrenches that the plant's ABA
// then starts from.
TEST(ClosedLoopSharing, FlAllocationAndIdealRhsAreBitIdenticalWithTheLoan) {
  expectSameRhsWithAndWithoutLoan(paperScenario("fig5_fl_alloc"));
  expectSameRhsWithAndWithoutLoan(paperScenario("fig6_fl_ideal"));
}
TEST(ClosedLoopSharing, RestoringRobotRhsIsBitIdenticalWithTheLoan) {
  // The SMC and GSTA restoring scenarios give the controller the CG = CB robot (it does not
  // know the offset): another model, so no loan; with the plant's robot as its model, a loan.
  for (const char* name : {"fig2_smc", "fig3_gsta"}) {
    Scenario sc = paperScenario(name, "paper_restoring");
    const RobotModel plant(sc.robot), controller_model(sc.controller_robot);
    auto control = makeControl(sc, plant, controller_model);
    EXPECT_FALSE(ClosedLoop(plant, *control, sc.plant_options).sharesWorkspace()) << name;
    sc.controller_robot = sc.robot;
    expectSameRhsWithAndWithoutLoan(sc);
  }
  expectSameRhsWithAndWithoutLoan(paperScenario("fig6_fl_ideal", "paper_restoring"));
}
TEST(ClosedLoopSharing, RescaledRestoringTermIsNotTakenOverByThePlant) {
  // Feedback linearisation's n = C zeta + D zeta + restoring_scale g differs from the plant's:
  // the plant may reuse only the unscaled link wrenches (a wrong reuse would change zeta_dot by
  // (1 - 0.5) M^-1 g).
  // The robot with its CB above the CG: g is not zero.
  Scenario sc = paperScenario("fig5_fl_alloc", "paper_restoring");
  sc.dynamic_control.restoring_scale = 0.5;
  expectSameRhsWithAndWithoutLoan(sc);
}

TEST(ClosedLoopSharing, LoanOnlyWhenTheModelsAndStatesAgree) {
  const Scenario sc = paperScenario("fig2_smc");
  const RobotModel plant(sc.robot), same_content(sc.controller_robot);
  {
    auto c = makeControl(sc, plant, plant);  // the same object
    EXPECT_TRUE(ClosedLoop(plant, *c, sc.plant_options).sharesWorkspace());
  }
  {
    auto c = makeControl(sc, plant, same_content);  // another object, same content
    ClosedLoop loop(plant, *c, sc.plant_options);
    EXPECT_TRUE(loop.sharesWorkspace());
    loop.setSampled(true);  // the held command belongs to another state
    EXPECT_FALSE(loop.sharesWorkspace());
    EXPECT_NE(&dynamic_cast<DynamicControl&>(*c).workspace(), &loop.workspace());  // ended
    loop.setSampled(false);
    EXPECT_TRUE(loop.sharesWorkspace());
  }
  {
    // The paper's model-error case: the controller's Table 1 model, the Table 3 plant.
    const Scenario mismatch = paperScenario("fig7_smc_table3");
    const RobotModel p3(mismatch.robot), c1(mismatch.controller_robot);
    auto c = makeControl(mismatch, p3, c1);
    EXPECT_FALSE(ClosedLoop(p3, *c, mismatch.plant_options).sharesWorkspace());
  }
  {
    ClosedLoopOptions noisy = sc.plant_options;
    noisy.noise.position_m = 1e-3;  // what the controller sees is not the true state
    auto c = makeControl(sc, plant, same_content);
    EXPECT_FALSE(ClosedLoop(plant, *c, noisy).sharesWorkspace());
  }
  {
    auto c = makeControl(sc, plant, same_content);
    auto& dc = dynamic_cast<DynamicControl&>(*c);
    const DynamicsWorkspace* lent = nullptr;
    {
      ClosedLoop loop(plant, *c, sc.plant_options);
      lent = &loop.workspace();
      EXPECT_EQ(&dc.workspace(), lent);
    }
    EXPECT_NE(&dc.workspace(), lent);  // the loop's end ends the loan
  }
}

/// A controller that evaluates its inner controller at a state other than the one it is given
/// (as measurement noise would) while claiming the plant's model: the plant must notice from
/// the stages' stamps and compute everything itself.
class ShiftedStateControl final : public ControlSystem {
 public:
  explicit ShiftedStateControl(std::unique_ptr<ControlSystem> inner) : inner_(std::move(inner)) {}
  int numStates() const override { return inner_->numStates(); }
  void initialState(double t0, const PlantState& p, Eigen::Ref<VecX> xc) const override {
    inner_->initialState(t0, p, xc);
  }
  void evaluate(double t, const PlantState& measured, const Eigen::Ref<const VecX>& xc,
                ActuatorCommand& cmd, Eigen::Ref<VecX> xc_dot) override {
    shifted_ = measured;
    shifted_.config.joint_angles_rad[2] += 1e-3;
    shifted_.zeta[0] += 1e-3;
    inner_->evaluate(t, shifted_, xc, cmd, xc_dot);
  }
  const RobotModel* model() const override { return inner_->model(); }
  bool lendWorkspace(DynamicsWorkspace* ws) override { return inner_->lendWorkspace(ws); }

 private:
  std::unique_ptr<ControlSystem> inner_;
  PlantState shifted_;
};

TEST(ClosedLoopSharing, StagesOfAnotherStateAreNotReused) {
  const Scenario sc = paperScenario("fig2_smc");
  const RobotModel plant(sc.robot);
  ShiftedStateControl a(makeControl(sc, plant, plant)), b(makeControl(sc, plant, plant));
  ClosedLoopOptions off = sc.plant_options;
  off.share_controller_workspace = false;
  ClosedLoop shared(plant, a, sc.plant_options), own(plant, b, off);
  ASSERT_TRUE(shared.sharesWorkspace());
  for (const auto& [t, x] : randomStates(shared, sc, 4, 7)) {
    VecX xa(x.size()), xb(x.size());
    shared.rhs(t, x, xa);
    own.rhs(t, x, xb);
    EXPECT_EQ(xa, xb);
  }
}

}  // namespace
}  // namespace aiauv
