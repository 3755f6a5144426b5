// Spatial inertia transforms (math/spatial.hpp) against their definition I_A = X^T I_B X with
// X = [R^T, -R^T S(p); 0, R^T] the matrix of twistToChild, formed densely here.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "aiauv/math/rotation.hpp"
#include "aiauv/math/spatial.hpp"
#include "support/same_bits.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

Mat6 twistToChildMatrix(const Transform& T_AB) {
  const Mat3 Rt = T_AB.R.transpose();
  Mat6 X = Mat6::Zero();
  X.topLeftCorner<3, 3>() = Rt;
  X.topRightCorner<3, 3>() = -Rt * skew(T_AB.p);
  X.bottomRightCorner<3, 3>() = Rt;
  return X;
}

Mat6 randomSymmetric(std::mt19937& rng) {
  const MatX A = randomVector(rng, 36, 5.0).reshaped(6, 6);
  return Mat6(A + A.transpose());
}

TEST(SpatialInertia, IsTheCongruenceByTheTwistTransform) {
  std::mt19937 rng(17u);
  for (int k = 0; k < 50; ++k) {
    Transform T;
    T.p = randomVector(rng, 3, 2.0);
    T.R = rotationFromEulerZYX(randomVector(rng, 3, 3.0));
    const Mat6 X = twistToChildMatrix(T);
    const Vec6 nu = randomVector(rng, 6, 1.0);
    EXPECT_MATRIX_NEAR(twistToChild(T, nu), X * nu, 1e-13);  // X is twistToChild's matrix
    const Mat6 I_B = randomSymmetric(rng);
    EXPECT_MATRIX_NEAR(inertiaToParent(T, I_B), X.transpose() * I_B * X, 1e-12);
    // Plane rotations about a coordinate axis, the joints' fast path.
    for (int axis = 0; axis < 3; ++axis) {
      Transform Ta = T;
      Ta.R = axisAngleRotation(Vec3::Unit(axis), 1.7 * (k + 1) / 50.0);
      const Mat6 Xa = twistToChildMatrix(Ta);
      Mat6 sum = I_B;
      addInertiaToParent(Ta, I_B, axis, sum);
      EXPECT_MATRIX_NEAR(sum, I_B + Xa.transpose() * I_B * Xa, 1e-12) << "axis " << axis;
      // An offset along x only (a chain's joint at the end of its parent link): its own path.
      Ta.p = Vec3(T.p.x(), 0.0, 0.0);
      const Mat6 Xx = twistToChildMatrix(Ta);
      Mat6 sum_x = I_B;
      addInertiaToParent(Ta, I_B, axis, sum_x);
      EXPECT_MATRIX_NEAR(sum_x, I_B + Xx.transpose() * I_B * Xx, 1e-12) << "axis " << axis;
    }
    // The same with a general rotation.
    Transform Tx = T;
    Tx.p = Vec3(T.p.x(), 0.0, 0.0);
    const Mat6 Xx = twistToChildMatrix(Tx);
    EXPECT_MATRIX_NEAR(inertiaToParent(Tx, I_B), Xx.transpose() * I_B * Xx, 1e-12);
  }
}

// ABA's step: the articulated inertia after its joint's rank-1 downdate, I - d U U^T, carried
// to the parent without forming it; every rotation shape, with and without the offset along x.
TEST(SpatialInertia, DowndatedInertiaToParentIsTheCongruenceOfTheDowndate) {
  std::mt19937 rng(29u);
  for (int k = 0; k < 50; ++k) {
    const Mat6 I_B = randomSymmetric(rng);
    const Vec6 U = randomVector(rng, 6, 3.0);
    const double d = 0.1 + 0.02 * k;
    const Mat6 J = I_B - d * U * U.transpose();
    for (int axis = -1; axis < 3; ++axis) {
      for (bool along_x : {false, true}) {
        Transform T;
        T.p = randomVector(rng, 3, 2.0);
        if (along_x) T.p = Vec3(T.p.x(), 0.0, 0.0);
        T.R = axis < 0 ? rotationFromEulerZYX(randomVector(rng, 3, 3.0))
                       : axisAngleRotation(Vec3::Unit(axis), 1.7 * (k + 1) / 50.0 - 0.4);
        const Mat6 X = twistToChildMatrix(T);
        const Mat6 I_A = randomSymmetric(rng);
        Mat6 sum = I_A;
        addDowndatedInertiaToParent(T, I_B, U, d, axis, sum);
        const Mat6 expected = I_A + X.transpose() * J * X;
        const double scale = (X.cwiseAbs().transpose() * J.cwiseAbs() * X.cwiseAbs()).maxCoeff();
        EXPECT_LE((sum - expected).cwiseAbs().maxCoeff(), 1e-14 * scale)
            << "axis " << axis << ", along_x " << along_x;
        EXPECT_EQ(Mat6(sum - I_A), Mat6((sum - I_A).transpose())) << "exactly symmetric";
      }
    }
  }
}

/// A rotation about coordinate axis a by angle q with exact zeros and one, as a joint's.
Mat3 planeRotation(int a, double q) {
  const int i = (a + 1) % 3, j = (a + 2) % 3;
  Mat3 R = Mat3::Zero();
  R(a, a) = 1.0;
  R(i, i) = R(j, j) = std::cos(q);
  R(j, i) = std::sin(q);
  R(i, j) = -std::sin(q);
  return R;
}

/// Entry by entry with sameBits, so that a difference in the last bit fails (+0 == -0 passes;
/// support/same_bits.hpp for native builds).
template <typename A, typename B>
void expectBitIdentical(const A& a, const B& b, const char* what) {
  ASSERT_EQ(a.size(), b.size());
  for (Eigen::Index k = 0; k < a.size(); ++k)
    EXPECT_TRUE(sameBits(a.data()[k], b.data()[k])) << what << " entry " << k;
}

// The shaped transforms of the joints (plane rotation, offset along x) give the general
// transforms' results to the bit: the products they skip only added exact zeros.
TEST(SpatialShapedTransforms, EqualTheGeneralOnesBitForBit) {
  std::mt19937 rng(18u);
  for (int k = 0; k < 50; ++k) {
    const double q = 3.0 * (randomVector(rng, 1, 1.0))[0];
    const Vec6 nu = randomVector(rng, 6, 2.0);
    const Vec3 v = nu.head<3>();
    for (int axis = 0; axis < 3; ++axis) {
      Transform T;
      T.R = planeRotation(axis, q);
      const Vec3 Rv = T.R * v, Rtv = T.R.transpose() * v;
      expectBitIdentical(planeRotate(T.R, axis, v), Rv, "R v");
      expectBitIdentical(planeRotateTransposed(T.R, axis, v), Rtv, "R^T v");
      for (bool along_x : {false, true}) {
        T.p = randomVector(rng, 3, 1.5);
        if (along_x) T.p.tail<2>().setZero();
        const TransformShape shape{axis, along_x};
        expectBitIdentical(twistToChild(T, nu, shape), twistToChild(T, nu), "twistToChild");
        expectBitIdentical(wrenchToParent(T, nu, shape), wrenchToParent(T, nu), "wrenchToParent");
      }
    }
  }
}

// The packet-pair functions of the shaped transforms and ABA's forward pass: the same entries
// and sums as the half-vector forms.
TEST(SpatialPacketPairs, EqualTheHalfVectorFormsBitForBit) {
  std::mt19937 rng(23u);
  for (int k = 0; k < 20; ++k) {
    const Vec6 x = randomVector(rng, 6, 3.0);
    const Vec3 w = randomVector(rng, 3, 3.0);
    Vec3 a, b;
    spatial_detail::toHalves(x, a, b);
    expectBitIdentical(a, Vec3(x.head<3>()), "toHalves head");
    expectBitIdentical(b, Vec3(x.tail<3>()), "toHalves tail");
    expectBitIdentical(spatial_detail::fromHalves(a, b), x, "fromHalves(toHalves)");
    Vec6 in_place = x;
    in_place.tail<3>() += w;
    expectBitIdentical(spatial_detail::plusAngular(x, w), in_place, "plusAngular");
  }
}

}  // namespace
}  // namespace aiauv::test
