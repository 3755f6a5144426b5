#pragma once
// Spatial algebra in body coordinates, linear part first.
//
// A Transform T_AB holds frame B's pose in frame A: a point r_B maps to r_A = R_AB r_B + p_AB.
// Twists and wrenches are expressed in the frame named by their suffix; twistToChild /
// wrenchToParent change the frame of a quantity between two rigidly attached frames.
#include "aiauv/math/types.hpp"

namespace aiauv {

/// Skew-symmetric matrix with skew(a) b = a x b.
inline Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

struct Transform {
  Mat3 R = Mat3::Identity();  ///< rotation of B relative to A
  Vec3 p = Vec3::Zero();      ///< origin of B in A [m]

  static Transform identity() { return {}; }
  /// T_AC = T_AB * T_BC.
  Transform operator*(const Transform& bc) const { return {R * bc.R, R * bc.p + p}; }
  Transform inverse() const { return {R.transpose(), -(R.transpose() * p)}; }
  Vec3 apply(const Vec3& r_B) const { return R * r_B + p; }
};

/// Twist of frame A (expressed in A) re-expressed for the rigidly attached frame B, given T_AB:
/// v_B = R^T (v_A + w_A x p), w_B = R^T w_A.
inline Vec6 twistToChild(const Transform& T_AB, const Vec6& nu_A) {
  Vec6 out;
  const Vec3 w = nu_A.tail<3>();
  out.head<3>().noalias() = T_AB.R.transpose() * (nu_A.head<3>() + w.cross(T_AB.p));
  out.tail<3>().noalias() = T_AB.R.transpose() * w;
  return out;
}

/// Twist of frame B (in B) re-expressed for frame A, given T_AB (inverse of twistToChild).
inline Vec6 twistToParent(const Transform& T_AB, const Vec6& nu_B) {
  Vec6 out;
  out.tail<3>().noalias() = T_AB.R * nu_B.tail<3>();
  out.head<3>().noalias() = T_AB.R * nu_B.head<3>();
  out.head<3>() += T_AB.p.cross(out.tail<3>());
  return out;
}

/// Wrench acting on B (in B, about B's origin) re-expressed in A about A's origin:
/// F_A = R F_B, M_A = R M_B + p x F_A. This is the transpose of twistToChild.
inline Vec6 wrenchToParent(const Transform& T_AB, const Vec6& f_B) {
  Vec6 out;
  out.head<3>().noalias() = T_AB.R * f_B.head<3>();
  out.tail<3>().noalias() = T_AB.R * f_B.tail<3>();
  out.tail<3>() += T_AB.p.cross(out.head<3>());
  return out;
}

/// Motion cross product nu x m (the spatial "ad" operator): the rate of change of a motion
/// vector m fixed in a frame moving with twist nu. [w x m_v + v x m_w; w x m_w].
inline Vec6 motionCross(const Vec6& nu, const Vec6& m) {
  Vec6 out;
  const Vec3 v = nu.head<3>(), w = nu.tail<3>();
  out.head<3>() = w.cross(m.head<3>()) + v.cross(m.tail<3>());
  out.tail<3>() = w.cross(m.tail<3>());
  return out;
}

/// Force cross product nu x* h for a momentum h = [h_v; h_w]: [w x h_v; w x h_w + v x h_v].
/// Kirchhoff's equations in body coordinates read d/dt h + nu x* h = f; the v x h_v part is
/// the Munk moment when the inertia includes added mass.
inline Vec6 forceCross(const Vec6& nu, const Vec6& h) {
  Vec6 out;
  const Vec3 v = nu.head<3>(), w = nu.tail<3>();
  out.head<3>() = w.cross(h.head<3>());
  out.tail<3>() = w.cross(h.tail<3>()) + v.cross(h.head<3>());
  return out;
}

/// R M R^T. rotation_axis = 0, 1 or 2 promises that R is a rotation about that coordinate axis
/// (a plane rotation: 24 instead of 54 multiplications); -1 means a general rotation.
Mat3 rotateCongruent(const Mat3& R, const Mat3& M, int rotation_axis = -1);

/// Spatial inertia of a body given in frame B (about B's origin) re-expressed in frame A, given
/// T_AB: I_A = X^T I_B X with X = [R^T, -R^T S(p); 0, R^T] the matrix of twistToChild
/// (nu_B = X nu_A; R, p of T_AB, S = skew). Exploits the rotation/translation structure instead
/// of two dense 6x6 products. Accepts any symmetric 6x6 (rigid + added mass). rotation_axis as
/// in rotateCongruent, for T_AB.R.
Mat6 inertiaToParent(const Transform& T_AB, const Mat6& I_B, int rotation_axis = -1);
/// I_A += inertiaToParent(T_AB, I_B, rotation_axis), without the temporary (CRBA's hot loop).
void addInertiaToParent(const Transform& T_AB, const Mat6& I_B, int rotation_axis, Mat6& I_A);

/// Rigid-body spatial inertia about the frame origin for mass m [kg], centre of gravity r_g [m]
/// and rotational inertia I_o about the origin [kg m^2]: [m I, -m S(r_g); m S(r_g), I_o].
inline Mat6 rigidBodyInertia(double mass_kg, const Vec3& r_g_m, const Mat3& I_origin_kgm2) {
  Mat6 M;
  M.topLeftCorner<3, 3>() = mass_kg * Mat3::Identity();
  M.topRightCorner<3, 3>() = -mass_kg * skew(r_g_m);
  M.bottomLeftCorner<3, 3>() = mass_kg * skew(r_g_m);
  M.bottomRightCorner<3, 3>() = I_origin_kgm2;
  return M;
}

}  // namespace aiauv
