#pragma once
// Rotations: ZYX Euler angles (roll phi, pitch theta, yaw psi; R = Rz(psi) Ry(theta) Rx(phi)),
// axis-angle, and the angle wrap used by angular task errors.
#include "aiauv/math/types.hpp"

namespace aiauv {

/// R = Rz(yaw) Ry(pitch) Rx(roll), rpy_rad = [roll, pitch, yaw].
Mat3 rotationFromEulerZYX(const Vec3& rpy_rad);
/// Inverse of rotationFromEulerZYX: [atan2(R32,R33), -asin(R31), atan2(R21,R11)].
Vec3 eulerZYXFromRotation(const Mat3& R);
/// T(Theta) with dTheta/dt = T(Theta) omega_body (singular at pitch = +-90 deg).
Mat3 eulerRateMatrix(const Vec3& rpy_rad);
/// Rotation by angle_rad about a unit axis (Rodrigues).
Mat3 axisAngleRotation(const Vec3& unit_axis, double angle_rad);
/// Rotation vector (axis * angle) of R, angle in [0, pi].
Vec3 rotationLog(const Mat3& R);
/// Wrap an angle to [-pi, pi).
double wrapToPi(double angle_rad);

}  // namespace aiauv
