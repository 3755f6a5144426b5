#include "aiauv/math/rotation.hpp"

#include <cmath>

namespace aiauv {

Mat3 rotationFromEulerZYX(const Vec3& rpy_rad) {
  return (Eigen::AngleAxisd(rpy_rad.z(), Vec3::UnitZ()) *
          Eigen::AngleAxisd(rpy_rad.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy_rad.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

Vec3 eulerZYXFromRotation(const Mat3& R) {
  // Clamp guards asin against |R31| marginally above 1 from rounding.
  const double s = std::max(-1.0, std::min(1.0, -R(2, 0)));
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(s), std::atan2(R(1, 0), R(0, 0))};
}

Mat3 eulerRateMatrix(const Vec3& rpy_rad) {
  const double sphi = std::sin(rpy_rad.x()), cphi = std::cos(rpy_rad.x());
  const double cth = std::cos(rpy_rad.y()), tth = std::tan(rpy_rad.y());
  Mat3 T;
  T << 1.0, sphi * tth, cphi * tth, 0.0, cphi, -sphi, 0.0, sphi / cth, cphi / cth;
  return T;
}

Mat3 axisAngleRotation(const Vec3& unit_axis, double angle_rad) {
  // Rodrigues' formula; cheaper than constructing an AngleAxis and converting.
  const double s = std::sin(angle_rad), c = std::cos(angle_rad), t = 1.0 - c;
  const double x = unit_axis.x(), y = unit_axis.y(), z = unit_axis.z();
  Mat3 R;
  R << t * x * x + c, t * x * y - s * z, t * x * z + s * y,  //
      t * x * y + s * z, t * y * y + c, t * y * z - s * x,   //
      t * x * z - s * y, t * y * z + s * x, t * z * z + c;
  return R;
}

Vec3 rotationLog(const Mat3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

double wrapToPi(double angle_rad) {
  // Wrap to [-pi, pi).
  double a = std::fmod(angle_rad + M_PI, 2.0 * M_PI);
  if (a < 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

}  // namespace aiauv
