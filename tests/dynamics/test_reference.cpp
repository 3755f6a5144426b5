// The recursive algorithms of the library against the Jacobian-sum definitions of docs/model.md,
// "Equations of motion" (tests/support/jacobian_sum_reference.*), and self-checks of that
// reference.
#include <random>

#include <gtest/gtest.h>

#include "aiauv/actuation/thruster_map.hpp"
#include "aiauv/dynamics/forward_dynamics.hpp"
#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/jacobians.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/mass_matrix.hpp"
#include "aiauv/math/rotation.hpp"
#include "support/jacobian_sum_reference.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

constexpr int kSamples = 6;
constexpr double kTight = 1e-12;

/// check(i, ui) for every link i of the model (ui: its index into the reference's arrays),
/// with the link's name in the failure messages.
template <class Check>
void forEachLink(const RobotModel& model, Check check) {
  for (int i = 0; i < model.numLinks(); ++i) {
    SCOPED_TRACE("link " + model.link(i).name);
    check(i, static_cast<std::size_t>(i));
  }
}

class DynamicsReference : public ::testing::TestWithParam<RobotCase> {
 protected:
  DynamicsReference() : model_(GetParam().make()), ws_(model_) {}

  void evaluate(const PlantState& s) {
    updateKinematics(model_, ws_, s.config);
    updateVelocities(model_, ws_, s.zeta);
  }

  /// kSamples random states, each evaluated in ws_, passed to check with its reference
  /// kinematics.
  template <class Check>
  void forEachSample(Check check) {
    for (int n = 0; n < kSamples; ++n) {
      const PlantState s = randomState(model_, rng_);
      evaluate(s);
      check(s, referenceKinematics(model_, s.config, s.zeta));
    }
  }

  RobotModel model_;
  DynamicsWorkspace ws_;
  std::mt19937 rng_{20240611u};
};

TEST_P(DynamicsReference, LinkPoses) {
  forEachSample([&](const PlantState&, const ReferenceKinematics& k) {
    forEachLink(model_, [&](int, std::size_t ui) {
      EXPECT_MATRIX_NEAR(ws_.T_world_link[ui].R, k.R_world_link[ui], kTight);
      EXPECT_MATRIX_NEAR(ws_.T_world_link[ui].p, k.p_world_link[ui], kTight);
    });
  });
}

TEST_P(DynamicsReference, LinkAndPointJacobians) {
  const int nv = model_.numVelocities();
  MatX J(6, nv);
  forEachSample([&](const PlantState&, const ReferenceKinematics& k) {
    forEachLink(model_, [&](int i, std::size_t ui) {
      linkJacobian(model_, ws_, i, J);
      EXPECT_MATRIX_NEAR(J, k.J[ui], kTight);
      // Frame at point r, axes parallel to the link: v_r = v + w x r.
      const Vec3 r = randomVector(rng_, 3, 0.5);
      MatX X = MatX::Identity(6, 6);
      X.block<3, 3>(0, 3) = -skew(r);
      pointJacobian(model_, ws_, i, r, J);
      EXPECT_MATRIX_NEAR(J, X * k.J[ui], kTight);
    });
  });
}

TEST_P(DynamicsReference, LinkTwistsAndVelocityProductAccelerations) {
  const Vec3 current = model_.fluid().current_world_m_s;
  forEachSample([&](const PlantState&, const ReferenceKinematics& k) {
    forEachLink(model_, [&](int, std::size_t ui) {
      EXPECT_MATRIX_NEAR(ws_.nu_link[ui], k.nu[ui], kTight);
      Vec6 nu_r = k.nu[ui];
      nu_r.head<3>() -= k.R_world_link[ui].transpose() * current;
      EXPECT_MATRIX_NEAR(ws_.nu_rel_link[ui], nu_r, kTight);
      EXPECT_MATRIX_NEAR(ws_.nu_dot_bias_link[ui], k.J_dot_zeta[ui], kTight);
    });
  });
}

TEST_P(DynamicsReference, MassMatrix) {
  for (int n = 0; n < kSamples; ++n) {
    const PlantState s = randomState(model_, rng_);
    updateKinematics(model_, ws_, s.config);
    computeMassMatrix(model_, ws_);
    const ReferenceDynamics ref = referenceDynamics(model_, s.config, s.zeta);
    EXPECT_MATRIX_NEAR(ws_.mass_matrix, ref.M, kTight);
  }
}

TEST_P(DynamicsReference, GeneralizedForces) {
  for (int n = 0; n < kSamples; ++n) {
    const PlantState s = randomState(model_, rng_, n % 2 == 0 ? 1.0 : 0.2);
    evaluate(s);
    const ReferenceDynamics ref = referenceDynamics(model_, s.config, s.zeta);
    computeBiasForce(model_, ws_);
    EXPECT_MATRIX_NEAR(ws_.bias_force, ref.bias, kTight) << "C(q, zeta) zeta";
    computeDragForce(model_, ws_);
    EXPECT_MATRIX_NEAR(ws_.drag_force, ref.drag, kTight) << "D(q, zeta) zeta";
    computeRestoringForce(model_, ws_);
    EXPECT_MATRIX_NEAR(ws_.restoring_force, ref.restoring, kTight) << "g(q, R)";
    computeNonlinearForce(model_, ws_);
    EXPECT_MATRIX_NEAR(ws_.nonlinear_force, VecX(ref.bias + ref.drag + ref.restoring), kTight)
        << "C zeta + D zeta + g";
  }
}

TEST_P(DynamicsReference, InverseDynamics) {
  const int nv = model_.numVelocities();
  VecX tau(nv);
  for (int n = 0; n < kSamples; ++n) {
    const PlantState s = randomState(model_, rng_);
    const VecX zeta_dot = randomVector(rng_, nv, 2.0);
    evaluate(s);
    inverseDynamics(model_, ws_, zeta_dot, tau);
    EXPECT_MATRIX_NEAR(tau, referenceInverseDynamics(model_, s.config, s.zeta, zeta_dot), kTight);
  }
}

TEST_P(DynamicsReference, ThrusterColumnsAndJointBlock) {
  const int nv = model_.numVelocities(), nt = model_.numThrusters(), nj = model_.numJoints();
  for (int n = 0; n < kSamples; ++n) {
    const PlantState s = randomState(model_, rng_);
    updateKinematics(model_, ws_, s.config);
    computeActuationMatrix(model_, ws_);
    ASSERT_EQ(ws_.actuation_matrix.rows(), nv);
    ASSERT_EQ(ws_.actuation_matrix.cols(), nt + nj);
    const ReferenceDynamics ref = referenceDynamics(model_, s.config, s.zeta);
    EXPECT_MATRIX_NEAR(ws_.actuation_matrix.leftCols(nt), ref.thrusters, kTight);
    MatX joint_block = MatX::Zero(nv, nj);
    joint_block.bottomRows(nj).setIdentity();
    EXPECT_MATRIX_NEAR(ws_.actuation_matrix.rightCols(nj), joint_block, 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Dynamics, DynamicsReference, ::testing::ValuesIn(allRobotCases()),
                         RobotCaseName());

// ---------------------------------------------------------------------------------------------
// Self-checks of the reference against finite differences of its own kinematics.

class ReferenceSelfCheck : public ::testing::TestWithParam<RobotCase> {
 protected:
  ReferenceSelfCheck() : model_(GetParam().make()) {}
  /// kSamples random states, each passed to check with the reference kinematics there (k) and
  /// at the configurations advanced along zeta by +h (kp) and -h (km).
  template <class Check>
  void forEachSample(double h, Check check) {
    for (int n = 0; n < kSamples; ++n) {
      const PlantState s = randomState(model_, rng_);
      check(s, referenceKinematics(model_, s.config, s.zeta),
            referenceKinematics(model_, referenceAdvance(s.config, s.zeta, h), s.zeta),
            referenceKinematics(model_, referenceAdvance(s.config, s.zeta, -h), s.zeta));
    }
  }

  RobotModel model_;
  std::mt19937 rng_{77u};
};

using Kinematics = const ReferenceKinematics&;

TEST_P(ReferenceSelfCheck, JacobianIsDerivativeOfPoses) {
  const double h = 1e-6;
  forEachSample(h, [&](const PlantState&, Kinematics k, Kinematics kp, Kinematics km) {
    forEachLink(model_, [&](int, std::size_t ui) {
      const Vec3 v_world = (kp.p_world_link[ui] - km.p_world_link[ui]) / (2.0 * h);
      const Vec3 w_world =
          rotationLog(kp.R_world_link[ui] * km.R_world_link[ui].transpose()) / (2.0 * h);
      Vec6 nu_fd;
      nu_fd << k.R_world_link[ui].transpose() * v_world, k.R_world_link[ui].transpose() * w_world;
      EXPECT_MATRIX_NEAR(k.nu[ui], nu_fd, 1e-8);
      // Rotations stay orthonormal.
      EXPECT_MATRIX_NEAR(k.R_world_link[ui] * k.R_world_link[ui].transpose(), Mat3::Identity(),
                         1e-13);
    });
  });
}

TEST_P(ReferenceSelfCheck, AnalyticJDotZetaMatchesFiniteDifference) {
  const double h = 1e-5;
  forEachSample(h, [&](const PlantState& s, Kinematics k, Kinematics kp, Kinematics km) {
    forEachLink(model_, [&](int, std::size_t ui) {
      const Vec6 fd = (kp.J[ui] - km.J[ui]) * s.zeta / (2.0 * h);
      EXPECT_MATRIX_NEAR(k.J_dot_zeta[ui], fd, 1e-8);
    });
  });
}

TEST_P(ReferenceSelfCheck, CoriolisMatrixTimesZetaIsBias) {
  // C(q, zeta) as a matrix is defined without current: robots with one are taken without it.
  RobotDescription d = GetParam().make();
  d.fluid.current_world_m_s.setZero();
  const RobotModel model(d);
  for (int n = 0; n < kSamples; ++n) {
    const PlantState s = randomState(model, rng_);
    const MatX C = referenceCoriolisMatrix(model, s.config, s.zeta, 1e-5);
    const ReferenceDynamics ref = referenceDynamics(model, s.config, s.zeta);
    EXPECT_MATRIX_NEAR(VecX(C * s.zeta), ref.bias, 1e-8);
  }
}

INSTANTIATE_TEST_SUITE_P(Reference, ReferenceSelfCheck, ::testing::ValuesIn(allRobotCases()),
                         RobotCaseName());

// ---------------------------------------------------------------------------------------------
// One physical motion described about two different base links a and b. With
// zeta_b = X zeta_a, X = [J_a,b; 0 I] (J_a,b: body Jacobian of link b in model a), the link poses
// and twists agree, M_a = X^T M_b X, and for the same physical accelerations
// (zeta_dot_b = X zeta_dot_a + [J_dot_a,b zeta_a; 0]) the generalized forces satisfy
// tau_a = X^T tau_b. (C zeta alone is not invariant: zeta_dot_a = 0 is not zeta_dot_b = 0.)

void expectBaseIndependence(const RobotDescription& description, const std::string& other_base) {
  const RobotModel a(description);
  const RobotModel b(withBaseLink(description, other_base));
  ASSERT_NE(a.baseLink(), b.baseLink());
  DynamicsWorkspace wa(a), wb(b);
  const int nv = a.numVelocities(), nj = a.numJoints();
  std::mt19937 rng(5u);
  VecX tau_a(nv), tau_b(nv);
  for (int n = 0; n < kSamples; ++n) {
    const PlantState sa = randomState(a, rng);
    const VecX zeta_dot_a = randomVector(rng, nv, 2.0);
    const auto ub = static_cast<std::size_t>(b.baseLink());
    const ReferenceKinematics k = referenceKinematics(a, sa.config, sa.zeta);
    MatX X = MatX::Zero(nv, nv);
    X.topRows(6) = k.J[ub];
    X.bottomRightCorner(nj, nj).setIdentity();

    PlantState sb = PlantState::zero(b);
    sb.config.p_world_base_m = k.p_world_link[ub];
    sb.config.q_world_base = Quat(k.R_world_link[ub]);
    sb.config.joint_angles_rad = sa.config.joint_angles_rad;
    sb.zeta = X * sa.zeta;
    VecX zeta_dot_b = X * zeta_dot_a;
    zeta_dot_b.head<6>() += k.J_dot_zeta[ub];

    updateKinematics(a, wa, sa.config);
    updateVelocities(a, wa, sa.zeta);
    updateKinematics(b, wb, sb.config);
    updateVelocities(b, wb, sb.zeta);
    for (int i = 0; i < a.numLinks(); ++i) {
      const auto ui = static_cast<std::size_t>(i);
      EXPECT_MATRIX_NEAR(wb.T_world_link[ui].R, wa.T_world_link[ui].R, 1e-12);
      EXPECT_MATRIX_NEAR(wb.T_world_link[ui].p, wa.T_world_link[ui].p, 1e-12);
      EXPECT_MATRIX_NEAR(wb.nu_link[ui], wa.nu_link[ui], 1e-12);
    }
    computeMassMatrix(a, wa);
    computeMassMatrix(b, wb);
    EXPECT_MATRIX_NEAR(wa.mass_matrix, MatX(X.transpose() * wb.mass_matrix * X), 1e-12);
    inverseDynamics(a, wa, zeta_dot_a, tau_a);
    inverseDynamics(b, wb, zeta_dot_b, tau_b);
    EXPECT_MATRIX_NEAR(tau_a, VecX(X.transpose() * tau_b), 1e-12);
  }
}

TEST(DynamicsReferenceBase, EelumeRootVersusCentreAndHead) {
  expectBaseIndependence(eelumeTable1(), "link5");
  expectBaseIndependence(eelumeWithOffsets(), "link9");
}

TEST(DynamicsReferenceBase, TreeRootVersusArmTip) {
  expectBaseIndependence(withCurrent(branchedTree(), Vec3(0.3, -0.1, 0.05)), "a2");
  expectBaseIndependence(branchedTree(), "b1");
}

}  // namespace
}  // namespace aiauv::test
