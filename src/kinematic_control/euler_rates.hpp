#pragma once
// ZYX Euler-angle rates from the rotation itself (task.cpp's errorRate): Theta_dot = E(Theta)
// omega_body without the angles' atan2/asin and E's sin/cos/tan. With R = Rz(psi) Ry(theta)
// Rx(phi): R(2,1) = c_theta s_phi, R(2,2) = c_theta c_phi, R(2,0) = -s_theta, so E's entries
// are ratios of R's last row and c_theta = hypot(R(2,1), R(2,2)) (>= 0, as asin's theta).
// Singular at c_theta = 0 (gimbal lock), like E itself; tests/kinematic_control/test_srmtp_fast_paths.cpp checks
// it against eulerRateMatrix(eulerZYXFromRotation(R)) omega.
#include <cmath>

#include "aiauv/math/types.hpp"

namespace aiauv::task_detail {

inline Vec3 eulerZYXRates(const Mat3& R, const Vec3& omega_body) {
  const double r21 = R(2, 1), r22 = R(2, 2), s_theta = -R(2, 0);
  const double c2 = r21 * r21 + r22 * r22, c_theta = std::sqrt(c2);
  // c_theta (s_phi omega_y + c_phi omega_z): the body rate about the yaw axis' projection.
  const double u = r21 * omega_body.y() + r22 * omega_body.z();
  return {omega_body.x() + s_theta * u / c2, (r22 * omega_body.y() - r21 * omega_body.z()) / c_theta,
          u / c2};
}

}  // namespace aiauv::task_detail
