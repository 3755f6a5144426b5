#include "aiauv/model/link_physics.hpp"

#include <cmath>

#include "aiauv/math/spatial.hpp"
#include "aiauv/model/hull_physics.hpp"

namespace aiauv {

Mat6 solidCylinderInertia(double mass_kg, double length_m, double radius_m) {
  const double r2 = radius_m * radius_m, l2 = length_m * length_m;
  // About the end of the cylinder (parallel-axis theorem applied to the transverse axes).
  const Mat3 I_o = mass_kg * Vec3(r2 / 2.0, r2 / 4.0 + l2 / 3.0, r2 / 4.0 + l2 / 3.0).asDiagonal();
  return rigidBodyInertia(mass_kg, Vec3(length_m / 2.0, 0.0, 0.0), I_o);
}

Mat6 solidCylinderInertia(double mass_kg, double length_m, double radius_m,
                          const Vec3& centroid_m) {
  // The centred cylinder keeps the closed form above (bit for bit).
  if (centroid_m == Vec3(length_m / 2.0, 0.0, 0.0))
    return solidCylinderInertia(mass_kg, length_m, radius_m);
  const double r2 = radius_m * radius_m, l2 = length_m * length_m;
  const Mat3 I_c = mass_kg * Vec3(r2 / 2.0, r2 / 4.0 + l2 / 12.0, r2 / 4.0 + l2 / 12.0).asDiagonal();
  const Mat3 shift =
      centroid_m.squaredNorm() * Mat3::Identity() - centroid_m * centroid_m.transpose();
  return rigidBodyInertia(mass_kg, centroid_m, I_c + mass_kg * shift);
}

Mat6 cylinderAddedMass(double length_m, double radius_m, double density_kg_m3,
                       const HydroCoefficients& c) {
  const double l = length_m;
  const double k = density_kg_m3 * M_PI * radius_m * radius_m * c.added_mass_coefficient;
  Mat6 M = Mat6::Zero();
  M(0, 0) = k * c.added_mass_ratio_surge * l;
  M(1, 1) = k * l;
  M(2, 2) = k * l;
  M(1, 5) = M(5, 1) = k * l * l / 2.0;
  M(2, 4) = M(4, 2) = -k * l * l / 2.0;
  M(4, 4) = k * l * l * l / 3.0;
  M(5, 5) = k * l * l * l / 3.0;
  return M;
}

LinkDragConstants makeDragConstants(double length_m, double radius_m, double density_kg_m3,
                                    const HydroCoefficients& c, int points,
                                    CrossflowLeverArm lever_arm) {
  const double r = radius_m, l = length_m, rho = density_kg_m3;
  LinkDragConstants d;
  d.length_m = l;
  d.surge_quadratic = 0.5 * rho * M_PI * r * r * c.drag_surge;
  d.roll_quadratic = 0.5 * rho * M_PI * l * r * r * r * r * c.drag_roll;
  d.crossflow = rho * r * c.drag_crossflow;
  d.linear = rho * r * l * c.drag_linear_crossflow;  // times the 1 m/s reference speed
  d.linear_surge_ratio = c.linear_drag_surge;
  d.linear_roll_r2 = c.linear_drag_roll * r * r;
  d.points = points;
  d.lever_arm = lever_arm;
  return d;
}

Vec3 linkCentreOfBuoyancy(const LinkDescription& link) {
  return link.cb_m.value_or(Vec3(link.length_m / 2.0, 0.0, 0.0));
}

Vec3 linkCentreOfGravity(const LinkDescription& link, const RestoringDescription& restoring) {
  if (link.cg_m) return *link.cg_m;
  const double separation_m = link.cb_above_cg_m.value_or(restoring.cb_above_cg_m);
  return linkCentreOfBuoyancy(link) - Vec3(0.0, 0.0, separation_m);
}

Mat6 linkRigidBodyInertia(const LinkDescription& link, const RestoringDescription& restoring) {
  if (link.rigid_body_inertia) return *link.rigid_body_inertia;
  return solidCylinderInertia(link.mass_kg, link.length_m, link.radius_m,
                              linkCentreOfGravity(link, restoring));
}

Mat6 linkAddedMass(const LinkDescription& link, const RobotDescription& robot) {
  switch (link.hydrodynamic_model) {
    case HydrodynamicModel::kCylinder:
      if (link.added_mass) return *link.added_mass;
      return cylinderAddedMass(link.length_m, link.radius_m, robot.fluid.density_kg_m3,
                               link.hydrodynamics.value_or(robot.hydrodynamics));
    case HydrodynamicModel::kHull:
      return link.hull ? hullAddedMassAtLinkOrigin(link.hull->added_mass, link.hull->origin_m)
                       : Mat6(Mat6::Zero());
    case HydrodynamicModel::kNone:
      break;
  }
  return Mat6::Zero();
}

namespace {

/// The trapezoid moments of the cross-flow speed over the strip, S_m = sum_k w_k V_k s_k^m for
/// m = 0, 1, 2 (s_k = k h lever_scale, V_k = |(v + s_k r, w - s_k q)|, w_k = h halved at the
/// ends): the four strip integrals of linkDragWrench are linear in them, e.g. Y = v S0 + r S1,
/// so each station costs one square root and three products. The speeds in a loop without a
/// carried dependence (its square roots vectorise: this file is compiled with -fno-math-errno),
/// then the sums in two lanes (even and odd stations). N > 0 fixes n = N at compile time (the
/// loops unroll), N = 0 takes n <= kMaxVectorStations at run time.
struct StripMoments {
  double S0 = 0.0, S1 = 0.0, S2 = 0.0;
};

constexpr int kMaxVectorStations = 32;

template <int N>
StripMoments stripMoments(int n_runtime, double h, double lever_scale, double v, double w,
                          double q, double r) {
  constexpr int kSize = N > 0 ? N : kMaxVectorStations;
  const int n = N > 0 ? N : n_runtime;
  double s[kSize], V[kSize];
  for (int k = 0; k < n; ++k) {
    s[k] = k * h * lever_scale;
    const double vy = v + s[k] * r, vz = w - s[k] * q;
    V[k] = std::sqrt(vy * vy + vz * vz) * h;
  }
  V[0] *= 0.5;
  V[n - 1] *= 0.5;
  Eigen::Array2d m0(0.0, 0.0), m1(0.0, 0.0), m2(0.0, 0.0);
  int k = 0;
  for (; k + 1 < n; k += 2) {
    const Eigen::Array2d Vk(V[k], V[k + 1]), sk(s[k], s[k + 1]);
    const Eigen::Array2d Vs = Vk * sk;
    m0 += Vk;
    m1 += Vs;
    m2 += Vs * sk;
  }
  StripMoments out;
  out.S0 = m0[0] + m0[1];
  out.S1 = m1[0] + m1[1];
  out.S2 = m2[0] + m2[1];
  if (k < n) {  // odd n: the last station
    out.S0 += V[k];
    out.S1 += V[k] * s[k];
    out.S2 += V[k] * s[k] * s[k];
  }
  return out;
}

// The default number of stations (robot-format.md), unrolled.
constexpr int kDefaultStations = 10;

}  // namespace

Vec6 linkDragWrench(const LinkDragConstants& c, const Vec6& nu) {
  const double u = nu[0], v = nu[1], w = nu[2], p = nu[3], q = nu[4], r = nu[5];
  const double l = c.length_m;
  Vec6 d;
  d[0] = c.surge_quadratic * std::abs(u) * u;
  d[3] = c.roll_quadratic * std::abs(p) * p;

  // Cross-flow strip integrals over s in [0, l], trapezoid rule on c.points stations. In the
  // normalised (MATLAB-compatible) form the lever arm is s/l everywhere in the integrand; both
  // forms keep nu^T d = c * integral V^3 ds >= 0, so the drag stays dissipative.
  const double lever_scale = c.lever_arm == CrossflowLeverArm::kNormalised ? 1.0 / l : 1.0;
  const int n = c.points;
  const double h = l / (n - 1);
  StripMoments m;
  if (n == kDefaultStations) {
    m = stripMoments<kDefaultStations>(n, h, lever_scale, v, w, q, r);
  } else if (n <= kMaxVectorStations) {
    m = stripMoments<0>(n, h, lever_scale, v, w, q, r);
  } else {
    for (int k = 0; k < n; ++k) {
      const double s = k * h * lever_scale;
      const double vy = v + s * r, vz = w - s * q;
      double V = std::sqrt(vy * vy + vz * vz) * h;
      if (k == 0 || k == n - 1) V *= 0.5;
      m.S0 += V;
      m.S1 += V * s;
      m.S2 += V * s * s;
    }
  }
  // With vy = v + s r and vz = w - s q: Y = sum V vy, Z = sum V vz, Mq = -sum V s vz,
  // Nr = sum V s vy; in lane pairs (Y, Z) = (v, w) S0 + (r, -q) S1, (Mq, Nr) = (q, r) S2 +
  // (-w, v) S1 (the same products and sums: negation is exact). Pairs, not scalars: GCC
  // otherwise packs the scalars into vectors through the stack, a store-forwarding stall.
  using Pair = Eigen::Array2d;
  const Pair YZ = Pair(v, w) * m.S0 + Pair(r, -q) * m.S1;
  const Pair MN = Pair(q, r) * m.S2 + Pair(-w, v) * m.S1;
  const double kL = c.linear;
  const Pair lin_12 = kL * (Pair(v, w) + (0.5 * l) * Pair(r, -q));
  const Pair lin_45 = kL * (Pair(-0.5 * l, 0.5 * l) * Pair(w, v) + (l * l / 3.0) * Pair(q, r));
  d[0] += kL * c.linear_surge_ratio * u;
  d[3] += kL * c.linear_roll_r2 * p;
  d[1] = c.crossflow * YZ[0] + lin_12[0];
  d[2] = c.crossflow * YZ[1] + lin_12[1];
  d.segment<2>(4) = (c.crossflow * MN + lin_45).matrix();
  return d;
}

Vec6 linkRestoringWrench(const LinkModel& link, const Mat3& R_world_link, double density_kg_m3,
                         const Vec3& gravity_world_m_s2) {
  const Vec3 g_link = R_world_link.transpose() * gravity_world_m_s2;
  const Vec3 weight = link.mass_kg * g_link;
  const Vec3 buoyancy = -density_kg_m3 * link.displaced_volume_m3 * g_link;
  Vec6 out;
  out.head<3>() = -(weight + buoyancy);
  out.tail<3>() = -(link.cg_m.cross(weight) + link.cb_m.cross(buoyancy));
  return out;
}

}  // namespace aiauv
