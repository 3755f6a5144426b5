// Structural properties of the equations of motion (docs/model.md, Remark 1), the
// consistency of forward and inverse dynamics, library Jacobians against finite differences of
// the library's own kinematics, and the per-link formulas and numbers of docs/model.md.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "aiauv/dynamics/forward_dynamics.hpp"
#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/jacobians.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/mass_matrix.hpp"
#include "aiauv/math/rotation.hpp"
#include "aiauv/model/link_physics.hpp"
#include "support/jacobian_sum_reference.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

constexpr int kSamples = 6;

class DynamicsProperties : public ::testing::TestWithParam<RobotCase> {
 protected:
  DynamicsProperties() : model_(GetParam().make()), ws_(model_) {}

  MatX massMatrixAt(const Configuration& c) {
    updateKinematics(model_, ws_, c);
    computeMassMatrix(model_, ws_);
    return ws_.mass_matrix;
  }

  RobotModel model_;
  DynamicsWorkspace ws_;
  std::mt19937 rng_{31337u};
};

TEST_P(DynamicsProperties, MassMatrixIsSymmetricPositiveDefinite) {
  for (int n = 0; n < kSamples; ++n) {
    const MatX M = massMatrixAt(randomConfiguration(model_, rng_));
    EXPECT_MATRIX_NEAR(M, MatX(M.transpose()), 1e-14);
    const Eigen::SelfAdjointEigenSolver<MatX> eig(M);
    ASSERT_EQ(eig.info(), Eigen::Success);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 1e-9 * eig.eigenvalues().maxCoeff())
        << "eigenvalues " << eig.eigenvalues().transpose();
  }
  // Also the straight configuration (the paper's initial state).
  const MatX M0 = massMatrixAt(Configuration::zero(model_));
  EXPECT_EQ(Eigen::LLT<MatX>(M0).info(), Eigen::Success);
}

// x^T (M_dot - 2 C) x = 0: M_dot by central differences of the library's M along zeta, C the
// Jacobian-sum matrix of the reference (no current: the matrix form is defined without it).
// (Robots with a current are taken without it: C(q, zeta) as a matrix is defined without one.)
TEST_P(DynamicsProperties, MassMatrixDerivativeMinusTwoCIsSkewSymmetric) {
  RobotDescription d = GetParam().make();
  d.fluid.current_world_m_s.setZero();
  const RobotModel model(d);
  DynamicsWorkspace ws(model);
  auto massMatrix = [&](const Configuration& c) {
    updateKinematics(model, ws, c);
    computeMassMatrix(model, ws);
    return ws.mass_matrix;
  };
  const double h = 1e-5;
  const int nv = model.numVelocities();
  for (int n = 0; n < kSamples; ++n) {
    const PlantState s = randomState(model, rng_);
    const MatX M_dot = (massMatrix(integrateConfiguration(s.config, s.zeta, h)) -
                        massMatrix(integrateConfiguration(s.config, s.zeta, -h))) /
                       (2.0 * h);
    const MatX C = referenceCoriolisMatrix(model, s.config, s.zeta, 1e-5);
    const MatX N = M_dot - 2.0 * C;
    const double scale = M_dot.norm() + 2.0 * C.norm();
    ASSERT_GT(scale, 0.0);
    EXPECT_MATRIX_NEAR(MatX(N + N.transpose()) / scale, MatX::Zero(nv, nv), 1e-6);
    for (int m = 0; m < 5; ++m) {
      const VecX x = randomVector(rng_, nv);
      EXPECT_LE(std::abs(x.dot(N * x)), 1e-6 * scale * x.squaredNorm());
    }
  }
}

TEST_P(DynamicsProperties, DragIsDissipative) {
  // Without current, zeta^T D(q, zeta) zeta > 0 for every zeta that moves a damped link (a
  // cylinder in a fluid of positive density, or a hull), and exactly 0 otherwise (links out of
  // the fluid: a space robot, a multirotor, a UVMS's dry gripper).
  RobotDescription d = GetParam().make();
  d.fluid.current_world_m_s.setZero();
  const RobotModel model(d);
  DynamicsWorkspace ws(model);
  const int nv = model.numVelocities();
  for (int n = 0; n < 4 * kSamples; ++n) {
    const Configuration c = randomConfiguration(model, rng_);
    VecX zeta = randomZeta(model, rng_, n % 3 == 0 ? 0.05 : 1.0);
    if (n % 4 == 1) zeta.head<6>().setZero();               // joints only
    if (n % 4 == 2) zeta.tail(nv - 3).setZero();            // base translation only
    if (n % 4 == 3 && nv > 6) zeta.head(nv - 1).setZero();  // the last joint only
    if (zeta.isZero()) zeta[3] = 0.3;
    updateKinematics(model, ws, c);
    updateVelocities(model, ws, zeta);
    computeDragForce(model, ws);
    bool damped_link_moves = false;
    for (int i = 0; i < model.numLinks(); ++i) {
      const HydrodynamicModel m = model.link(i).hydrodynamic_model;
      const bool damped = m == HydrodynamicModel::kHull ||
                          (m == HydrodynamicModel::kCylinder && model.fluid().density_kg_m3 > 0.0);
      if (damped && ws.nu_rel_link[static_cast<std::size_t>(i)].norm() > 1e-12)
        damped_link_moves = true;
    }
    if (damped_link_moves) {
      EXPECT_GT(zeta.dot(ws.drag_force), 0.0) << "zeta = " << zeta.transpose();
    } else {
      EXPECT_EQ(zeta.dot(ws.drag_force), 0.0) << "zeta = " << zeta.transpose();
    }
  }
}

TEST_P(DynamicsProperties, ForwardDynamicsInvertsInverseDynamics) {
  const int nv = model_.numVelocities();
  VecX tau(nv), zeta_dot(nv);
  for (int n = 0; n < kSamples; ++n) {
    const PlantState s = randomState(model_, rng_);
    const VecX zeta_dot_in = randomVector(rng_, nv, 3.0);
    updateKinematics(model_, ws_, s.config);
    updateVelocities(model_, ws_, s.zeta);
    inverseDynamics(model_, ws_, zeta_dot_in, tau);
    forwardDynamics(model_, ws_, s, tau, zeta_dot);
    EXPECT_MATRIX_NEAR(zeta_dot, zeta_dot_in, 1e-10);
  }
}

TEST_P(DynamicsProperties, LibraryJacobiansMatchFiniteDifferencesOfLibraryKinematics) {
  const double h = 1e-6;
  const int nv = model_.numVelocities();
  MatX J(6, nv);
  for (int n = 0; n < kSamples; ++n) {
    const PlantState s = randomState(model_, rng_);
    std::vector<Vec3> points;
    for (int i = 0; i < model_.numLinks(); ++i)
      points.push_back(randomVector(rng_, 3, 0.6));
    auto poses = [&](double t) {
      updateKinematics(model_, ws_, integrateConfiguration(s.config, s.zeta, t));
      return ws_.T_world_link;
    };
    const std::vector<Transform> Tp = poses(h), Tm = poses(-h), T0 = poses(0.0);
    for (int i = 0; i < model_.numLinks(); ++i) {
      const auto ui = static_cast<std::size_t>(i);
      SCOPED_TRACE("link " + model_.link(i).name);
      const Mat3& R = T0[ui].R;
      const Vec3 w_world = rotationLog(Tp[ui].R * Tm[ui].R.transpose()) / (2.0 * h);
      for (const Vec3& r : {Vec3(Vec3::Zero()), points[ui]}) {
        const Vec3 v_world = (Tp[ui].apply(r) - Tm[ui].apply(r)) / (2.0 * h);
        Vec6 nu_fd;
        nu_fd << R.transpose() * v_world, R.transpose() * w_world;
        if (r.isZero()) {
          linkJacobian(model_, ws_, i, J);
        } else {
          pointJacobian(model_, ws_, i, r, J);
        }
        EXPECT_MATRIX_NEAR(VecX(J * s.zeta), nu_fd, 1e-7) << "point " << r.transpose();
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Dynamics, DynamicsProperties, ::testing::ValuesIn(allRobotCases()),
                         RobotCaseName());

// ---------------------------------------------------------------------------------------------
// Per-link constants.

TEST(DynamicsModelNumbers, AddedMassOfTable1MatchesTheStripTheoryFormulas) {
  const RobotModel model(eelumeTable1());
  ASSERT_EQ(model.numLinks(), 9);
  ASSERT_EQ(model.numJoints(), 8);
  ASSERT_EQ(model.numThrusters(), 7);
  // The rows of docs/model.md, "Numbers for the Table 1 links": M_A(1,1), M_A(2,2), M_A(5,5),
  // M_A(2,6) (1-based).
  const double table[9][4] = {{3.155, 15.777, 2.0216, 4.891}, {0.509, 2.545, 0.0085, 0.127},
                              {3.003, 15.014, 1.7421, 4.429}, {0.509, 2.545, 0.0085, 0.127},
                              {4.072, 20.358, 4.3429, 8.143}, {0.509, 2.545, 0.0085, 0.127},
                              {3.003, 15.014, 1.7421, 4.429}, {0.509, 2.545, 0.0085, 0.127},
                              {1.883, 9.415, 0.4297, 1.742}};
  for (int i = 0; i < 9; ++i) {
    SCOPED_TRACE("link " + model.link(i).name);
    const Mat6& A = model.link(i).added_mass;
    EXPECT_NEAR(A(0, 0), table[i][0], 1e-3);
    EXPECT_NEAR(A(1, 1), table[i][1], 1e-3);
    EXPECT_NEAR(A(4, 4), table[i][2], 1e-3);
    EXPECT_NEAR(A(1, 5), table[i][3], 1e-3);
  }
}

TEST(DynamicsModelNumbers, Table1TotalsAndTopology) {
  const RobotModel model(eelumeTable1());
  double mass = 0.0, length = 0.0;
  for (const LinkModel& l : model.links()) {
    mass += l.mass_kg;
    length += l.length_m;
  }
  EXPECT_NEAR(mass, 85.6, 1e-9);
  EXPECT_NEAR(length, 3.37, 1e-9);
  EXPECT_EQ(model.baseLink(), model.findLink("link1"));
  EXPECT_EQ(model.numVelocities(), 14);
  EXPECT_EQ(model.numInputs(), 15);
  for (int j = 0; j < 8; ++j) {
    const JointModel& jm = model.joint(j);
    EXPECT_EQ(model.link(jm.parent_link).name, "link" + std::to_string(j + 1));
    EXPECT_EQ(model.link(jm.child_link).name, "link" + std::to_string(j + 2));
    EXPECT_MATRIX_NEAR(jm.placement.p, Vec3(model.link(jm.parent_link).length_m, 0.0, 0.0), 1e-15);
    EXPECT_MATRIX_NEAR(jm.placement.R, Mat3::Identity(), 1e-15);
    EXPECT_MATRIX_NEAR(jm.axis, j % 2 == 0 ? Vec3::UnitZ() : Vec3::UnitY(), 1e-15);
  }
  // Straight robot: link origins along +x at the cumulative lengths.
  DynamicsWorkspace ws(model);
  updateKinematics(model, ws, Configuration::zero(model));
  double x = 0.0;
  for (int i = 0; i < 9; ++i) {
    EXPECT_MATRIX_NEAR(ws.T_world_link[static_cast<std::size_t>(i)].p, Vec3(x, 0.0, 0.0), 1e-14);
    x += model.link(i).length_m;
  }
}

// The JointModel/ThrusterModel data the reference walks, against the description it came from.
TEST(DynamicsModelNumbers, JointAndThrusterDataFollowTheDescription) {
  for (const RobotDescription& d : {eelumeWithOffsets(), branchedTree()}) {
    const RobotModel model(d);
    for (const LinkDescription& ld : d.links) {
      if (ld.parent.empty()) continue;
      SCOPED_TRACE(d.name + " joint to " + ld.name);
      const int j = model.findJoint(ld.joint.name);
      ASSERT_GE(j, 0);
      const JointModel& jm = model.joint(j);
      EXPECT_EQ(jm.child_link, model.findLink(ld.name));
      EXPECT_EQ(jm.parent_link, model.findLink(ld.parent));
      const double parent_length = model.link(jm.parent_link).length_m;
      const Vec3 origin = ld.joint.origin_m.value_or(Vec3(parent_length, 0.0, 0.0));
      EXPECT_MATRIX_NEAR(jm.placement.p, origin, 1e-15);
      EXPECT_MATRIX_NEAR(jm.placement.R, rotationFromEulerZYX(ld.joint.rpy_rad), 1e-15);
      EXPECT_MATRIX_NEAR(jm.axis, Vec3(ld.joint.axis.normalized()), 1e-15);
    }
    ASSERT_EQ(model.numThrusters(), static_cast<int>(d.thrusters.size()));
    for (const ThrusterDescription& td : d.thrusters) {
      int k = 0;
      while (k < model.numThrusters() && model.thruster(k).name != td.name)
        ++k;
      ASSERT_LT(k, model.numThrusters()) << td.name;
      const ThrusterModel& tm = model.thruster(k);
      EXPECT_EQ(tm.link, model.findLink(td.link));
      EXPECT_MATRIX_NEAR(tm.position_m, td.position_m, 0.0);
      EXPECT_MATRIX_NEAR(tm.direction, Vec3(td.direction.normalized()), 1e-15);
      EXPECT_EQ(tm.max_thrust_n, td.max_thrust_n);
    }
  }
}

// M_RB, M_A and the inertia sum of every default link against the formulas of docs/model.md.
TEST(DynamicsModelNumbers, LinkInertiasFollowModelMdFormulas) {
  for (const RobotDescription& d : {eelumeTable1(), singleCylinder(), branchedTree()}) {
    const RobotModel model(d);
    const double rho = model.fluid().density_kg_m3;
    for (const LinkDescription& ld : d.links) {
      const int i = model.findLink(ld.name);
      ASSERT_GE(i, 0) << ld.name;
      const LinkModel& l = model.link(i);
      SCOPED_TRACE(d.name + " link " + l.name);
      EXPECT_EQ(l.mass_kg, ld.mass_kg);
      EXPECT_EQ(l.length_m, ld.length_m);
      const double m = l.mass_kg, len = l.length_m, r = l.radius_m;
      const Vec3 rg(len / 2.0, 0.0, 0.0);
      const Mat3 Io =
          m * Vec3(r * r / 2.0, r * r / 4.0 + len * len / 3.0, r * r / 4.0 + len * len / 3.0)
                  .asDiagonal();
      EXPECT_MATRIX_NEAR(l.rigid_body_inertia, rigidBodyInertia(m, rg, Io), 1e-14);
      if (ld.added_mass) {
        EXPECT_MATRIX_NEAR(l.added_mass, *ld.added_mass, 0.0);
      } else {
        const double k = rho * M_PI * r * r * l.hydrodynamics.added_mass_coefficient;
        const double a = l.hydrodynamics.added_mass_ratio_surge;
        Mat6 A = Mat6::Zero();
        A(0, 0) = a * len;
        A(1, 1) = A(2, 2) = len;
        A(1, 5) = A(5, 1) = len * len / 2.0;
        A(2, 4) = A(4, 2) = -len * len / 2.0;
        A(4, 4) = A(5, 5) = len * len * len / 3.0;
        EXPECT_MATRIX_NEAR(l.added_mass, Mat6(k * A), 1e-13);
      }
      EXPECT_MATRIX_NEAR(l.inertia, Mat6(l.rigid_body_inertia + l.added_mass), 1e-14);
      EXPECT_MATRIX_NEAR(l.cg_m, rg, 0.0);
      EXPECT_MATRIX_NEAR(l.cb_m, rg, 0.0);
      EXPECT_NEAR(l.displaced_volume_m3, m / rho, 1e-15);
    }
  }
}

// linkDragWrench against a direct transcription of docs/model.md, "Drag" (physical lever arm).
TEST(DynamicsModelNumbers, LinkDragFollowsModelMdFormulas) {
  const RobotModel model(eelumeWithOffsets());
  std::mt19937 rng(8u);
  const double rho = model.fluid().density_kg_m3;
  for (int i = 0; i < model.numLinks(); ++i) {
    const LinkModel& l = model.link(i);
    SCOPED_TRACE("link " + l.name);
    const HydroCoefficients& c = l.hydrodynamics;
    const double len = l.length_m, r = l.radius_m;
    for (int n = 0; n < 4; ++n) {
      const Vec6 nu = randomVector(rng, 6, 1.5);
      const double u = nu[0], v = nu[1], w = nu[2], p = nu[3], q = nu[4], rr = nu[5];
      Vec6 d = Vec6::Zero();
      d[0] = 0.5 * rho * M_PI * r * r * c.drag_surge * std::abs(u) * u;
      d[3] = 0.5 * rho * M_PI * len * std::pow(r, 4) * c.drag_roll * std::abs(p) * p;
      const double cc = rho * r * c.drag_crossflow;
      const int pts = l.drag.points;
      ASSERT_EQ(pts, 10);
      const double ds = len / (pts - 1);
      for (int k = 0; k < pts; ++k) {
        const double s = k * ds;
        const double wt = (k == 0 || k == pts - 1) ? 0.5 * ds : ds;
        const double vy = v + s * rr, vz = w - s * q;
        const double V = std::sqrt(vy * vy + vz * vz);
        d[1] += wt * cc * V * vy;
        d[2] += wt * cc * V * vz;
        d[4] += wt * cc * V * (-s) * vz;
        d[5] += wt * cc * V * s * vy;
      }
      const double kL = rho * r * len * c.drag_linear_crossflow;
      d[0] += kL * c.linear_drag_surge * u;
      d[1] += kL * (v + len / 2.0 * rr);
      d[2] += kL * (w - len / 2.0 * q);
      d[3] += kL * c.linear_drag_roll * r * r * p;
      d[4] += kL * (-len / 2.0 * w + len * len / 3.0 * q);
      d[5] += kL * (len / 2.0 * v + len * len / 3.0 * rr);
      EXPECT_MATRIX_NEAR(linkDragWrench(l.drag, nu), d, 1e-13);
    }
  }
}

// linkDragWrench's closing sums in lane pairs against the scalar form they replaced,
// with the same trapezoid moments (stations in order, even and odd stations in two lanes):
// bit for bit, for both lever arms and 7, 10 and 40 stations (the unrolled, runtime and
// scalar station loops).
Vec6 scalarFormDrag(const LinkDragConstants& c, const Vec6& nu) {
  const double u = nu[0], v = nu[1], w = nu[2], p = nu[3], q = nu[4], r = nu[5];
  const double l = c.length_m;
  const double lever_scale = c.lever_arm == CrossflowLeverArm::kNormalised ? 1.0 / l : 1.0;
  const int n = c.points;
  const double h = l / (n - 1);
  double S0 = 0.0, S1 = 0.0, S2 = 0.0;
  if (n <= 32) {
    double lane[3][2] = {{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}};
    std::vector<double> s(n), V(n);
    for (int k = 0; k < n; ++k) {
      s[k] = k * h * lever_scale;
      const double vy = v + s[k] * r, vz = w - s[k] * q;
      V[k] = std::sqrt(vy * vy + vz * vz) * h;
    }
    V[0] *= 0.5;
    V[n - 1] *= 0.5;
    int k = 0;
    for (; k + 1 < n; k += 2)
      for (int j = 0; j < 2; ++j) {
        const double Vs = V[k + j] * s[k + j];
        lane[0][j] += V[k + j];
        lane[1][j] += Vs;
        lane[2][j] += Vs * s[k + j];
      }
    S0 = lane[0][0] + lane[0][1];
    S1 = lane[1][0] + lane[1][1];
    S2 = lane[2][0] + lane[2][1];
    if (k < n) {
      S0 += V[k];
      S1 += V[k] * s[k];
      S2 += V[k] * s[k] * s[k];
    }
  } else {
    for (int k = 0; k < n; ++k) {
      const double s = k * h * lever_scale;
      const double vy = v + s * r, vz = w - s * q;
      double V = std::sqrt(vy * vy + vz * vz) * h;
      if (k == 0 || k == n - 1) V *= 0.5;
      S0 += V;
      S1 += V * s;
      S2 += V * s * s;
    }
  }
  Vec6 d;
  d[0] = c.surge_quadratic * std::abs(u) * u;
  d[3] = c.roll_quadratic * std::abs(p) * p;
  d[1] = c.crossflow * (v * S0 + r * S1);
  d[2] = c.crossflow * (w * S0 - q * S1);
  d[4] = c.crossflow * (q * S2 - w * S1);
  d[5] = c.crossflow * (v * S1 + r * S2);
  const double kL = c.linear;
  d[0] += kL * c.linear_surge_ratio * u;
  d[1] += kL * (v + 0.5 * l * r);
  d[2] += kL * (w - 0.5 * l * q);
  d[3] += kL * c.linear_roll_r2 * p;
  d[4] += kL * (-0.5 * l * w + l * l / 3.0 * q);
  d[5] += kL * (0.5 * l * v + l * l / 3.0 * r);
  return d;
}

TEST(DynamicsModelNumbers, LinkDragPairsEqualTheScalarFormBitForBit) {
  const RobotModel model(eelumeWithOffsets());
  std::mt19937 rng(11u);
  for (const CrossflowLeverArm arm : {CrossflowLeverArm::kPhysical, CrossflowLeverArm::kNormalised})
    for (const int points : {7, 10, 40})
      for (int i = 0; i < model.numLinks(); ++i) {
        LinkDragConstants c = model.link(i).drag;
        c.lever_arm = arm;
        c.points = points;
        for (int n = 0; n < 8; ++n) {
          const Vec6 nu = randomVector(rng, 6, 1.5);
          const Vec6 fast = linkDragWrench(c, nu), reference = scalarFormDrag(c, nu);
          for (int k = 0; k < 6; ++k)
            EXPECT_EQ(fast[k], reference[k])
                << "link " << i << " points " << points << " entry " << k;
        }
      }
}

TEST(DynamicsModelNumbers, LinkRestoringWrenchIsGravityAndBuoyancy) {
  const RobotModel model(eelumeWithOffsets());
  std::mt19937 rng(9u);
  const double rho = model.fluid().density_kg_m3;
  const Vec3 g = model.gravityWorld();
  EXPECT_MATRIX_NEAR(g, Vec3(0.0, 0.0, -9.81), 0.0);
  for (int i = 0; i < model.numLinks(); ++i) {
    const LinkModel& l = model.link(i);
    const Mat3 R = rotationFromEulerZYX(randomVector(rng, 3, 3.0));
    const Vec3 Fg = R.transpose() * (l.mass_kg * g);
    const Vec3 Fb = R.transpose() * (-rho * l.displaced_volume_m3 * g);
    Vec6 expected;
    expected << -(Fg + Fb), -(l.cg_m.cross(Fg) + l.cb_m.cross(Fb));
    EXPECT_MATRIX_NEAR(linkRestoringWrench(l, R, rho, g), expected, 1e-13) << l.name;
  }
}

}  // namespace
}  // namespace aiauv::test
