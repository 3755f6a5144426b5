#include "aiauv/math/rotation.hpp"

#include <cmath>

#include "aiauv/math/spatial.hpp"

namespace aiauv {

Mat3 rotateCongruent(const Mat3& R, const Mat3& M, int rotation_axis) {
  if (rotation_axis < 0) return R * M * R.transpose();
  // R is the identity outside the (i, j) plane: mix rows i, j, then columns i, j.
  const int i = (rotation_axis + 1) % 3, j = (rotation_axis + 2) % 3;
  const double a = R(i, i), b = R(i, j), c = R(j, i), d = R(j, j);
  Mat3 X = M;
  X.row(i) = a * M.row(i) + b * M.row(j);
  X.row(j) = c * M.row(i) + d * M.row(j);
  Mat3 Y = X;
  Y.col(i) = a * X.col(i) + b * X.col(j);
  Y.col(j) = c * X.col(i) + d * X.col(j);
  return Y;
}

namespace {
/// S(p) M, column by column as cross products.
Mat3 crossColumns(const Vec3& p, const Mat3& M) {
  Mat3 out;
  out.col(0) = p.cross(M.col(0));
  out.col(1) = p.cross(M.col(1));
  out.col(2) = p.cross(M.col(2));
  return out;
}
}  // namespace

Mat6 inertiaToParent(const Transform& T_AB, const Mat6& I_B, int rotation_axis) {
  // Rotate the blocks into A's orientation (still about B's origin), then shift the reference
  // point from B's origin to A's origin: with X = [I -S(p); 0 I] and I' = [A B; B^T C],
  // X^T I' X = [A, B - A S; B^T + S A, C + S B - B^T S - S A S]. A is symmetric, so
  // A S = -(S A)^T, and every product with S is a set of cross products.
  const Mat3& R = T_AB.R;
  const Mat3 A = rotateCongruent(R, I_B.topLeftCorner<3, 3>(), rotation_axis);
  const Mat3 B = rotateCongruent(R, I_B.topRightCorner<3, 3>(), rotation_axis);
  const Mat3 C = rotateCongruent(R, I_B.bottomRightCorner<3, 3>(), rotation_axis);
  const Vec3& p = T_AB.p;
  const Mat3 SA = crossColumns(p, A);
  const Mat3 AS = -SA.transpose();
  const Mat3 SB = crossColumns(p, B);
  Mat6 out;
  out.topLeftCorner<3, 3>() = A;
  out.topRightCorner<3, 3>() = B - AS;
  out.bottomLeftCorner<3, 3>() = out.topRightCorner<3, 3>().transpose();
  out.bottomRightCorner<3, 3>() = C + SB + SB.transpose() - crossColumns(p, AS);
  return out;
}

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
