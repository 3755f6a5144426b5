#pragma once
// Per-link physics as pure functions with explicit inputs: inertia of a solid cylinder,
// strip-theory added mass and drag, gravity and buoyancy (docs/model.md).
#include "aiauv/math/types.hpp"
#include "aiauv/model/robot_model.hpp"

namespace aiauv {

/// Rigid-body spatial inertia of a uniform solid cylinder along x in [0, l], about its end.
Mat6 solidCylinderInertia(double mass_kg, double length_m, double radius_m);

/// The same cylinder moved rigidly so that its centroid (its CG) is at centroid_m, link frame:
/// the rotational block follows the parallel-axis theorem, I_o = I_c + m (|c|^2 I - c c^T), so
/// the inertia stays positive definite for any offset. This is the default M_RB of a link with
/// an offset CG (docs/robot-format.md).
Mat6 solidCylinderInertia(double mass_kg, double length_m, double radius_m,
                          const Vec3& centroid_m);

/// Strip-theory added mass of a cylinder along x in [0, l], about its end (docs/model.md,
/// "Added mass of a cylinder").
Mat6 cylinderAddedMass(double length_m, double radius_m, double density_kg_m3,
                       const HydroCoefficients& coefficients);

/// A link's centre of buoyancy, link frame: cb_m, or the centroid (l/2, 0, 0).
Vec3 linkCentreOfBuoyancy(const LinkDescription& link);

/// A link's centre of gravity, link frame: cg_m, or below the CB by the link's (or the
/// robot's) CB-CG separation along link z.
Vec3 linkCentreOfGravity(const LinkDescription& link, const RestoringDescription& restoring);

/// A link's M_RB about its origin: rigid_body_inertia, or the solid cylinder at its CG.
Mat6 linkRigidBodyInertia(const LinkDescription& link, const RestoringDescription& restoring);

/// A link's M_A about its origin for its hydrodynamic model: the cylinder's (added_mass, or
/// strip theory with the link's or the robot's coefficients), the hull's moved to the origin,
/// or zero out of the fluid.
Mat6 linkAddedMass(const LinkDescription& link, const RobotDescription& robot);

LinkDragConstants makeDragConstants(double length_m, double radius_m, double density_kg_m3,
                                    const HydroCoefficients& coefficients, int points,
                                    CrossflowLeverArm lever_arm);

/// Drag d(nu_r) on the left-hand side of the equations of motion (the force on the link is
/// -d), for the link's twist relative to the water, link frame, about the link origin.
Vec6 linkDragWrench(const LinkDragConstants& c, const Vec6& nu_rel);

/// Restoring term g_i (left-hand side) of one link: minus the wrench of gravity at the CG and
/// buoyancy at the CB, link frame, about the link origin. R_world_link rotates link to world.
/// The definition, for any gravity direction: the plant's pass computes the same wrench from
/// LinkModel's net mass and first moment with gravity along -z (generalized_forces.cpp), and the
/// independent reference model of the tests (tests/support) uses this one.
Vec6 linkRestoringWrench(const LinkModel& link, const Mat3& R_world_link, double density_kg_m3,
                         const Vec3& gravity_world_m_s2);

}  // namespace aiauv
