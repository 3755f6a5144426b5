#include "aiauv/model/link_physics.hpp"

#include <cmath>

#include "aiauv/math/spatial.hpp"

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

namespace {

/// The four cross-flow trapezoid sums [Y, Z, Mq, Nr] of linkDragWrench over n stations of
/// spacing h (lever arm k h lever_scale): the stations' speeds first, in a loop without a
/// carried dependence (its square roots vectorise: this file is compiled with
/// -fno-math-errno), then the sums in station order in two lanes, [Y, Z] and [Nr, Mq]; each
/// lane adds the same products in the same order as one scalar loop (Mq - x == Mq + (-x)
/// exactly), so the bits are the same. N > 0 fixes n = N at compile time (the loops unroll,
/// the same operations), N = 0 takes n <= kMaxVectorStations at run time.
constexpr int kMaxVectorStations = 32;

template <int N>
void crossflowSums(int n_runtime, double h, double lever_scale, double v, double w, double q,
                   double r, double& Y, double& Z, double& Mq, double& Nr) {
  constexpr int kSize = N > 0 ? N : kMaxVectorStations;
  const int n = N > 0 ? N : n_runtime;
  double s[kSize], vy[kSize], vz[kSize], V[kSize];
  for (int k = 0; k < n; ++k) {
    s[k] = k * h * lever_scale;
    vy[k] = v + s[k] * r;
    vz[k] = w - s[k] * q;
    V[k] = std::sqrt(vy[k] * vy[k] + vz[k] * vz[k]) * h;
  }
  // Trapezoid weights h, halved at the ends (halving is exact: the same bits as h / 2).
  V[0] *= 0.5;
  V[n - 1] *= 0.5;
  Eigen::Array2d force(0.0, 0.0), moment(0.0, 0.0);
  for (int k = 0; k < n; ++k) {
    force += V[k] * Eigen::Array2d(vy[k], vz[k]);
    moment += (V[k] * s[k]) * Eigen::Array2d(vy[k], -vz[k]);
  }
  Y = force[0];
  Z = force[1];
  Nr = moment[0];
  Mq = moment[1];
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
  double Y = 0.0, Z = 0.0, Mq = 0.0, Nr = 0.0;
  if (n == kDefaultStations) {
    crossflowSums<kDefaultStations>(n, h, lever_scale, v, w, q, r, Y, Z, Mq, Nr);
  } else if (n <= kMaxVectorStations) {
    crossflowSums<0>(n, h, lever_scale, v, w, q, r, Y, Z, Mq, Nr);
  } else {
    // Many stations: one scalar loop, the same operations in the same order.
    for (int k = 0; k < n; ++k) {
      const double s = k * h * lever_scale;
      const double vy = v + s * r, vz = w - s * q;
      double V = std::sqrt(vy * vy + vz * vz) * h;
      if (k == 0 || k == n - 1) V *= 0.5;
      Y += V * vy;
      Z += V * vz;
      Mq -= V * s * vz;
      Nr += V * s * vy;
    }
  }
  d[1] = c.crossflow * Y;
  d[2] = c.crossflow * Z;
  d[4] = c.crossflow * Mq;
  d[5] = c.crossflow * Nr;

  const double kL = c.linear;
  d[0] += kL * c.linear_surge_ratio * u;
  d[1] += kL * (v + 0.5 * l * r);
  d[2] += kL * (w - 0.5 * l * q);
  d[3] += kL * c.linear_roll_r2 * p;
  d[4] += kL * (-0.5 * l * w + l * l / 3.0 * q);
  d[5] += kL * (0.5 * l * v + l * l / 3.0 * r);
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
