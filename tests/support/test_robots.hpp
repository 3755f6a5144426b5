#pragma once
// Robots built in C++ (no YAML) for the dynamics tests, seeded random states, and a matrix
// comparison function that prints both matrices on failure.
#include <functional>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aiauv/dynamics/plant_state.hpp"
#include "aiauv/math/types.hpp"
#include "aiauv/model/robot_description.hpp"
#include "aiauv/model/robot_model.hpp"

namespace aiauv::test {

/// The Eelume of the paper's Table 1: links link1..link9 in a chain, joints 1,3,5,7 about z and
/// 2,4,6,8 about y at the parent's end, radius 0.09 m, and the seven thrusters of docs/model.md
/// (limit 100 N). All defaults of docs/model.md (CG = CB = (l/2,0,0), neutral buoyancy).
RobotDescription eelumeTable1();

/// One neutrally buoyant solid cylinder "body" (no joints, no thrusters), m = rho pi r^2 l.
RobotDescription singleCylinder(double length_m = 0.8, double radius_m = 0.09);

/// eelumeTable1() with per-link CG/CB offsets, non-neutral buoyancy (some links heavy, some
/// light), one link with its own hydrodynamic coefficients and non-default joint origins/rpy.
RobotDescription eelumeWithOffsets();

/// A small branched tree: a vehicle body ("body") with two 2-link arms (a1-a2 and b1-b2) on
/// tilted joint frames with oblique (not normalised) axes, one link with a full symmetric
/// positive definite added-mass matrix, two thrusters on the body and one on an arm.
RobotDescription branchedTree();

/// A UVMS: a hull vehicle ("vehicle", hydrodynamic_model hull, full symmetric PD M_A and a
/// non-symmetric dissipative D_l given about an offset origin_m, diagonal D_q, CG below CB and
/// slightly heavy) with a 3-link cylinder arm on tilted joints ending in a gripper out of the
/// model's fluid (none); a thruster, a rotor and a torque source on the vehicle, a rotor and a
/// torque source on the arm.
RobotDescription uvmsWithHull();

/// A free-floating space robot: density 0, gravity 0, every link `none`; a base with two 2-link
/// arms (a tree), three reaction wheels on the base and one torque source on an arm link.
RobotDescription spaceRobot();

/// An aerial manipulator: density 0, gravity 9.81, every link `none`; a body with four rotors
/// (alternating spin, reaction torque) and a 2-link arm.
RobotDescription aerialManipulator();

/// Copies with one change each.
RobotDescription withBaseLink(RobotDescription d, const std::string& base_link);
RobotDescription withCurrent(RobotDescription d, const Vec3& current_world_m_s);
RobotDescription withLeverArm(RobotDescription d, CrossflowLeverArm lever_arm);
/// All drag coefficients zero (robot-wide and per-link overrides, hull damping).
RobotDescription withoutDrag(RobotDescription d);
/// No added mass at all: C_a = 0 everywhere, per-link added-mass overrides removed, hull M_A 0.
RobotDescription withoutAddedMass(RobotDescription d);

/// A named robot factory for TEST_P.
struct RobotCase {
  std::string name;
  std::function<RobotDescription()> make;
};
/// Printed by GoogleTest for a failing TEST_P instead of the object's bytes.
inline void PrintTo(const RobotCase& c, std::ostream* os) {
  *os << c.name;
}

/// Eelume, centre-link base, current, offsets, normalised lever arm, cylinder, tree, tree with
/// an arm tip as base and a current.
std::vector<RobotCase> allRobotCases();
/// Robots that are neutrally buoyant with CG = CB (g = 0) and have no current.
std::vector<RobotCase> neutralRobotCases();
/// Name generator for INSTANTIATE_TEST_SUITE_P.
struct RobotCaseName {
  std::string operator()(const ::testing::TestParamInfo<RobotCase>& info) const {
    return info.param.name;
  }
};

/// Uniform in [-1, 1] per entry, times scale.
VecX randomVector(std::mt19937& rng, int n, double scale = 1.0);
/// Random base pose (position in [-2, 2]^3, uniformly random orientation) and joint angles
/// uniform in [-joint_range, joint_range].
Configuration randomConfiguration(const RobotModel& model, std::mt19937& rng,
                                  double joint_range_rad = 1.2);
/// A moderate configuration for the kinematic layer's tests: base position in [-2, 2]^3, roll
/// within 0.4, pitch within 0.35 rad (well inside the Euler rows' +-90 deg singularity), any
/// yaw within 2.5, joint angles within 0.5 rad (far from the wrap of the orientation errors).
Configuration moderateConfiguration(const RobotModel& model, std::mt19937& rng);
/// Random zeta: base linear [-1,1] m/s, base angular [-0.8,0.8] rad/s, joint rates [-1,1].
VecX randomZeta(const RobotModel& model, std::mt19937& rng, double scale = 1.0);
PlantState randomState(const RobotModel& model, std::mt19937& rng, double scale = 1.0);

/// max_ij |a_ij - e_ij| <= tol * max(1, max_ij |e_ij|) (relative for quantities above 1,
/// absolute below). On failure prints both matrices and their difference.
::testing::AssertionResult matrixNearPredFormat(const char* a_expr, const char* e_expr,
                                                const char* tol_expr, const MatX& actual,
                                                const MatX& expected, double tol);

}  // namespace aiauv::test

#define EXPECT_MATRIX_NEAR(actual, expected, tol) \
  EXPECT_PRED_FORMAT3(::aiauv::test::matrixNearPredFormat, actual, expected, tol)
#define ASSERT_MATRIX_NEAR(actual, expected, tol) \
  ASSERT_PRED_FORMAT3(::aiauv::test::matrixNearPredFormat, actual, expected, tol)
