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

/// What is known in advance about a transform T_AB (a joint's, from the model): R a rotation
/// about coordinate axis `axis` (0, 1, 2; -1: a general rotation) and, with along_x, an offset
/// p = (p_x, 0, 0). The shaped transforms below skip the products with R's and p's structural
/// zeros and ones; the sums they leave out added exact zeros, so the results are the same.
struct TransformShape {
  int axis = -1;
  bool along_x = false;
};

namespace spatial_detail {

/// R v (Transposed: R^T v) for a rotation R about coordinate axis A (the identity outside the
/// plane of i = A + 1, j = A + 2 mod 3): 4 products instead of 9, with constant indices.
template <int A, bool Transposed>
inline Vec3 planeRotate(const Mat3& R, const Vec3& v) {
  constexpr int i = (A + 1) % 3, j = (A + 2) % 3;
  Vec3 out;
  out[A] = v[A];
  out[i] = R(i, i) * v[i] + (Transposed ? R(j, i) : R(i, j)) * v[j];
  out[j] = (Transposed ? R(i, j) : R(j, i)) * v[i] + R(j, j) * v[j];
  return out;
}

/// Vec6 [a; b] from its entries in pairs (0, 1), (2, 3), (4, 5), the layout of Eigen's
/// 16-byte packets. Assigned as two Vec3 halves, the (2, 3) packet straddles two stores that a
/// following packet load cannot forward from (a store-forwarding stall, seen in perf); the
/// values are the same.
inline Vec6 fromHalves(const Vec3& a, const Vec3& b) {
  Vec6 out;
  out.segment<2>(0) = Eigen::Vector2d(a[0], a[1]);
  out.segment<2>(2) = Eigen::Vector2d(a[2], b[0]);
  out.segment<2>(4) = Eigen::Vector2d(b[1], b[2]);
  return out;
}

/// The halves a, b of x = [a; b] read as x's three packets (the inverse of fromHalves). A Vec3
/// copy of x.tail<3>() loads the (3, 4) pair across the (2, 3) and (4, 5) packets, which stalls
/// when x was just stored as packets (the previous link's twist, seen in perf).
inline void toHalves(const Vec6& x, Vec3& a, Vec3& b) {
  const Eigen::Vector2d x01 = x.segment<2>(0), x23 = x.segment<2>(2), x45 = x.segment<2>(4);
  a = Vec3(x01[0], x01[1], x23[0]);
  b = Vec3(x23[1], x45[0], x45[1]);
}

/// nu + [0; w] in packet pairs (nu.tail<3>() += w loads and stores across packets, as above);
/// the same three sums.
inline Vec6 plusAngular(const Vec6& nu, const Vec3& w) {
  Vec6 out;
  out.segment<2>(0) = nu.segment<2>(0);
  out.segment<2>(2) = Eigen::Vector2d(nu[2], nu[3] + w[0]);
  out.segment<2>(4) = nu.segment<2>(4) + Eigen::Vector2d(w[1], w[2]);
  return out;
}

template <int A, bool AlongX>
inline Vec6 twistToChildShaped(const Transform& T_AB, const Vec6& nu_A) {
  Vec3 v, w;
  toHalves(nu_A, v, w);
  if constexpr (AlongX) {  // w x (p_x, 0, 0) = (0, w_z p_x, -w_y p_x)
    v.y() += w.z() * T_AB.p.x();
    v.z() -= w.y() * T_AB.p.x();
  } else {
    v += w.cross(T_AB.p);
  }
  return fromHalves(planeRotate<A, true>(T_AB.R, v), planeRotate<A, true>(T_AB.R, w));
}

template <int A, bool AlongX>
inline Vec6 wrenchToParentShaped(const Transform& T_AB, const Vec6& f_B) {
  Vec3 F_B, M_B;
  toHalves(f_B, F_B, M_B);
  const Vec3 F = planeRotate<A, false>(T_AB.R, F_B);
  Vec3 M = planeRotate<A, false>(T_AB.R, M_B);
  if constexpr (AlongX) {  // (p_x, 0, 0) x F = (0, -p_x F_z, p_x F_y)
    M[1] -= T_AB.p.x() * F[2];
    M[2] += T_AB.p.x() * F[1];
  } else {
    M += T_AB.p.cross(F);
  }
  return fromHalves(F, M);
}

}  // namespace spatial_detail

/// R v and R^T v for a rotation R about coordinate axis a (0, 1, 2).
inline Vec3 planeRotate(const Mat3& R, int a, const Vec3& v) {
  using spatial_detail::planeRotate;
  return a == 0 ? planeRotate<0, false>(R, v)
                : a == 1 ? planeRotate<1, false>(R, v) : planeRotate<2, false>(R, v);
}
inline Vec3 planeRotateTransposed(const Mat3& R, int a, const Vec3& v) {
  using spatial_detail::planeRotate;
  return a == 0 ? planeRotate<0, true>(R, v)
                : a == 1 ? planeRotate<1, true>(R, v) : planeRotate<2, true>(R, v);
}

/// twistToChild for a transform of known shape (see TransformShape).
inline Vec6 twistToChild(const Transform& T_AB, const Vec6& nu_A, TransformShape shape) {
  using namespace spatial_detail;
  switch (2 * shape.axis + (shape.along_x ? 1 : 0)) {
    case 0: return twistToChildShaped<0, false>(T_AB, nu_A);
    case 1: return twistToChildShaped<0, true>(T_AB, nu_A);
    case 2: return twistToChildShaped<1, false>(T_AB, nu_A);
    case 3: return twistToChildShaped<1, true>(T_AB, nu_A);
    case 4: return twistToChildShaped<2, false>(T_AB, nu_A);
    case 5: return twistToChildShaped<2, true>(T_AB, nu_A);
    default: return twistToChild(T_AB, nu_A);
  }
}

/// wrenchToParent for a transform of known shape (see TransformShape).
inline Vec6 wrenchToParent(const Transform& T_AB, const Vec6& f_B, TransformShape shape) {
  using namespace spatial_detail;
  switch (2 * shape.axis + (shape.along_x ? 1 : 0)) {
    case 0: return wrenchToParentShaped<0, false>(T_AB, f_B);
    case 1: return wrenchToParentShaped<0, true>(T_AB, f_B);
    case 2: return wrenchToParentShaped<1, false>(T_AB, f_B);
    case 3: return wrenchToParentShaped<1, true>(T_AB, f_B);
    case 4: return wrenchToParentShaped<2, false>(T_AB, f_B);
    case 5: return wrenchToParentShaped<2, true>(T_AB, f_B);
    default: return wrenchToParent(T_AB, f_B);
  }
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
/// I_A += inertiaToParent(T_AB, I_B - d U U^T, rotation_axis) for a symmetric I_B (ABA's
/// articulated inertia after its joint's rank-1 downdate, d = 1 / (S^T U)), without forming
/// the downdated matrix: the symmetric blocks' entries are computed once and mirrored, so the
/// added part is exactly symmetric.
void addDowndatedInertiaToParent(const Transform& T_AB, const Mat6& I_B, const Vec6& U,
                                 double d, int rotation_axis, Mat6& I_A);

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
