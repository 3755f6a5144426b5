#include "aiauv/math/spatial.hpp"

namespace aiauv {
namespace {

/// M <- R M R^T in place for a plane rotation about coordinate axis Axis (R is the identity
/// outside the (i, j) plane, so only rows and columns i, j mix), or a general R for Axis < 0.
/// The axis is a template parameter so the indices are constants (no index arithmetic in the
/// CRBA's and ABA's hot loops); the operations are the same for every Axis.
template <int Axis>
inline void rotateCongruentInPlace(const Mat3& R, Mat3& M) {
  if constexpr (Axis < 0) {
    M = R * M * R.transpose();
  } else {
    constexpr int i = (Axis + 1) % 3, j = (Axis + 2) % 3;
    const double a = R(i, i), b = R(i, j), c = R(j, i), d = R(j, j);
    for (int k = 0; k < 3; ++k) {
      const double mi = M(i, k), mj = M(j, k);
      M(i, k) = a * mi + b * mj;
      M(j, k) = c * mi + d * mj;
    }
    for (int k = 0; k < 3; ++k) {
      const double mi = M(k, i), mj = M(k, j);
      M(k, i) = a * mi + b * mj;
      M(k, j) = c * mi + d * mj;
    }
  }
}

inline void rotateCongruentInPlace(const Mat3& R, Mat3& M, int rotation_axis) {
  switch (rotation_axis) {
    case 0:
      return rotateCongruentInPlace<0>(R, M);
    case 1:
      return rotateCongruentInPlace<1>(R, M);
    case 2:
      return rotateCongruentInPlace<2>(R, M);
    default:
      return rotateCongruentInPlace<-1>(R, M);
  }
}

/// S(p) M, column by column as cross products. kAlongX promises p = (p_x, 0, 0) (a chain's
/// joint offset along the link): p x m = (0, -p_x m_z, p_x m_y), the products with the zero
/// components dropped, which added nothing (the same values up to the sign of a zero).
template <bool kAlongX>
inline Mat3 crossColumns(const Vec3& p, const Mat3& M) {
  Mat3 out;
  if constexpr (kAlongX) {
    const double px = p.x();
    out.row(0).setZero();
    out.row(1) = -px * M.row(2);
    out.row(2) = px * M.row(1);
  } else {
    out.col(0) = p.cross(M.col(0));
    out.col(1) = p.cross(M.col(1));
    out.col(2) = p.cross(M.col(2));
  }
  return out;
}

/// I_A += X^T [A B; B^T C] X for X = [I -S(p); 0 I], the blocks already in A's orientation:
/// [A, B - A S; B^T + S A, C + S B - B^T S - S A S] (A symmetric, so A S = -(S A)^T, and every
/// product with S is a set of cross products). kMirror: the corner's upper triangle is formed
/// once and mirrored (exactly symmetric); otherwise every entry is formed, in the same order.
template <bool kAlongX, bool kMirror>
inline void addShiftedBlocks(const Vec3& p, const Mat3& A, const Mat3& B, const Mat3& C,
                             Mat6& I_A) {
  const Mat3 SA = crossColumns<kAlongX>(p, A);
  const Mat3 top_right = B + SA.transpose();  // B - A S
  const Mat3 SB = crossColumns<kAlongX>(p, B);
  const Mat3 SAS = crossColumns<kAlongX>(p, SA.transpose());  // = -S A S
  Mat3 corner;
  if constexpr (kMirror) {
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r <= c; ++r)
        corner(r, c) = corner(c, r) = C(r, c) + SB(r, c) + SB(c, r) + SAS(r, c);
  } else {
    corner = C + SB + SB.transpose() + SAS;
  }
  // Column by column in packet pairs (spatial_detail::fromHalves): added as four 3 x 3 blocks,
  // each column's (2, 3) pair was loaded across two stores (store-forwarding stalls).
  for (int c = 0; c < 3; ++c) {
    I_A.col(c) += spatial_detail::fromHalves(A.col(c), top_right.row(c).transpose());
    I_A.col(3 + c) += spatial_detail::fromHalves(top_right.col(c), corner.col(c));
  }
}

template <int Axis, bool kAlongX>
void addInertiaToParentImpl(const Transform& T_AB, const Mat6& I_B, Mat6& I_A) {
  // Rotate the blocks into A's orientation (still about B's origin), then shift the reference
  // point from B's origin to A's origin (addShiftedBlocks).
  Mat3 A = I_B.topLeftCorner<3, 3>();
  Mat3 B = I_B.topRightCorner<3, 3>();
  Mat3 C = I_B.bottomRightCorner<3, 3>();
  rotateCongruentInPlace<Axis>(T_AB.R, A);
  rotateCongruentInPlace<Axis>(T_AB.R, B);
  rotateCongruentInPlace<Axis>(T_AB.R, C);
  addShiftedBlocks<kAlongX, false>(T_AB.p, A, B, C, I_A);
}

/// The symmetric 3x3 block rows/cols {r0, r1, r2} of J = I - d U U^T: 6 entries, mirrored.
inline Mat3 downdatedSymmetricBlock(const Mat6& I, const Vec6& U, const Vec6& dU, int o) {
  Mat3 M;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r <= c; ++r) M(r, c) = M(c, r) = I(o + r, o + c) - dU[o + r] * U[o + c];
  return M;
}

/// R M R^T for a symmetric M and a plane rotation about coordinate axis Axis (general R for
/// Axis < 0): each of the 6 distinct entries once, the result exactly symmetric.
template <int Axis>
inline void rotateSymmetricInPlace(const Mat3& R, Mat3& M) {
  if constexpr (Axis < 0) {
    const Mat3 RM = R * M;
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r <= c; ++r) M(r, c) = RM.row(r).dot(R.row(c));
    for (int c = 0; c < 3; ++c)
      for (int r = c + 1; r < 3; ++r) M(r, c) = M(c, r);
  } else {
    constexpr int a = Axis, i = (Axis + 1) % 3, j = (Axis + 2) % 3;
    const double rii = R(i, i), rij = R(i, j), rji = R(j, i), rjj = R(j, j);
    const double mia = M(i, a), mja = M(j, a), mii = M(i, i), mij = M(i, j), mjj = M(j, j);
    M(i, a) = M(a, i) = rii * mia + rij * mja;
    M(j, a) = M(a, j) = rji * mia + rjj * mja;
    // The (i, j) block: rows first (T = R2 M2), then T R2^T's upper triangle.
    const double tii = rii * mii + rij * mij, tij = rii * mij + rij * mjj;
    const double tji = rji * mii + rjj * mij, tjj = rji * mij + rjj * mjj;
    M(i, i) = tii * rii + tij * rij;
    M(i, j) = M(j, i) = tii * rji + tij * rjj;
    M(j, j) = tji * rji + tjj * rjj;
  }
}

template <int Axis, bool kAlongX>
void addDowndatedInertiaToParentImpl(const Transform& T_AB, const Mat6& I_B, const Vec6& U,
                                     double d, Mat6& I_A) {
  // J = I_B - d U U^T in blocks [A B; B^T C], A and C symmetric (each entry formed once), then
  // the same congruence as addInertiaToParentImpl with the symmetric blocks' entries computed
  // once and mirrored.
  const Vec6 dU = d * U;
  Mat3 A = downdatedSymmetricBlock(I_B, U, dU, 0);
  Mat3 C = downdatedSymmetricBlock(I_B, U, dU, 3);
  Mat3 B;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) B(r, c) = I_B(r, 3 + c) - dU[r] * U[3 + c];
  rotateSymmetricInPlace<Axis>(T_AB.R, A);
  rotateCongruentInPlace<Axis>(T_AB.R, B);
  rotateSymmetricInPlace<Axis>(T_AB.R, C);
  addShiftedBlocks<kAlongX, true>(T_AB.p, A, B, C, I_A);
}

template <bool kAlongX>
void addDowndatedInertiaToParentDispatch(const Transform& T_AB, const Mat6& I_B, const Vec6& U,
                                         double d, int rotation_axis, Mat6& I_A) {
  switch (rotation_axis) {
    case 0:
      return addDowndatedInertiaToParentImpl<0, kAlongX>(T_AB, I_B, U, d, I_A);
    case 1:
      return addDowndatedInertiaToParentImpl<1, kAlongX>(T_AB, I_B, U, d, I_A);
    case 2:
      return addDowndatedInertiaToParentImpl<2, kAlongX>(T_AB, I_B, U, d, I_A);
    default:
      return addDowndatedInertiaToParentImpl<-1, kAlongX>(T_AB, I_B, U, d, I_A);
  }
}

template <bool kAlongX>
void addInertiaToParentDispatch(const Transform& T_AB, const Mat6& I_B, int rotation_axis,
                                Mat6& I_A) {
  switch (rotation_axis) {
    case 0:
      return addInertiaToParentImpl<0, kAlongX>(T_AB, I_B, I_A);
    case 1:
      return addInertiaToParentImpl<1, kAlongX>(T_AB, I_B, I_A);
    case 2:
      return addInertiaToParentImpl<2, kAlongX>(T_AB, I_B, I_A);
    default:
      return addInertiaToParentImpl<-1, kAlongX>(T_AB, I_B, I_A);
  }
}

}  // namespace

Mat3 rotateCongruent(const Mat3& R, const Mat3& M, int rotation_axis) {
  Mat3 out = M;
  rotateCongruentInPlace(R, out, rotation_axis);
  return out;
}

void addInertiaToParent(const Transform& T_AB, const Mat6& I_B, int rotation_axis, Mat6& I_A) {
  // An offset along x only (the Eelume's joints at the end of the parent link): a third of the
  // cross products' multiplications.
  if (T_AB.p.y() == 0.0 && T_AB.p.z() == 0.0)
    return addInertiaToParentDispatch<true>(T_AB, I_B, rotation_axis, I_A);
  addInertiaToParentDispatch<false>(T_AB, I_B, rotation_axis, I_A);
}

void addDowndatedInertiaToParent(const Transform& T_AB, const Mat6& I_B, const Vec6& U,
                                 double d, int rotation_axis, Mat6& I_A) {
  if (T_AB.p.y() == 0.0 && T_AB.p.z() == 0.0)
    return addDowndatedInertiaToParentDispatch<true>(T_AB, I_B, U, d, rotation_axis, I_A);
  addDowndatedInertiaToParentDispatch<false>(T_AB, I_B, U, d, rotation_axis, I_A);
}

Mat6 inertiaToParent(const Transform& T_AB, const Mat6& I_B, int rotation_axis) {
  Mat6 out = Mat6::Zero();
  addInertiaToParent(T_AB, I_B, rotation_axis, out);
  return out;
}

}  // namespace aiauv
