#include "replay/link_mesh.hpp"

#include <algorithm>
#include <cmath>

namespace aiauv::replay_mesh {
namespace {

constexpr double kPi = 3.14159265358979323846;

void vertex(Mesh& m, const Vec3& p, const Vec3& n) {
  m.positions.insert(m.positions.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()),
                                         static_cast<float>(p.z())});
  m.normals.insert(m.normals.end(), {static_cast<float>(n.x()), static_cast<float>(n.y()),
                                     static_cast<float>(n.z())});
}

void triangle(Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  m.indices.insert(m.indices.end(), {a, b, c});
}

Mesh cylinder(double length, double r, int seg) {
  Mesh m;
  for (int i = 0; i <= seg; ++i) {  // the side: two rings with radial normals
    const double a = 2 * kPi * i / seg;
    const Vec3 n(0, std::cos(a), std::sin(a));
    vertex(m, Vec3(0, 0, 0) + r * n, n);
    vertex(m, Vec3(length, 0, 0) + r * n, n);
  }
  for (int i = 0; i < seg; ++i) {
    const auto b = static_cast<std::uint32_t>(2 * i);
    triangle(m, b, b + 2, b + 1);
    triangle(m, b + 1, b + 2, b + 3);
  }
  for (int end = 0; end < 2; ++end) {  // the caps, each a fan about its centre
    const Vec3 n(end ? 1.0 : -1.0, 0, 0);
    const double x = end ? length : 0.0;
    const auto c = static_cast<std::uint32_t>(m.vertices());
    vertex(m, Vec3(x, 0, 0), n);
    for (int i = 0; i <= seg; ++i) {
      const double a = 2 * kPi * i / seg;
      vertex(m, Vec3(x, r * std::cos(a), r * std::sin(a)), n);
    }
    for (int i = 0; i < seg; ++i) {
      const auto v = static_cast<std::uint32_t>(c + 1 + i);
      if (end) triangle(m, c, v, v + 1);
      else triangle(m, c, v + 1, v);
    }
  }
  return m;
}

Mesh box(const Vec3& centre, const Vec3& half) {
  Mesh m;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      Vec3 n = Vec3::Zero();
      n[axis] = sign;
      const Vec3 u = Vec3::Unit((axis + 1) % 3), v = Vec3::Unit((axis + 2) % 3);
      const auto base = static_cast<std::uint32_t>(m.vertices());
      for (int k = 0; k < 4; ++k) {
        const double su = (k == 1 || k == 2) ? 1 : -1, sv = k >= 2 ? 1 : -1;
        const Vec3 p = centre + (n.cwiseProduct(half)) + su * u.cwiseProduct(half) +
                       sv * v.cwiseProduct(half);
        vertex(m, p, n);
      }
      // u x v = n for the + face: (0,1,2), (0,2,3) are counter-clockwise seen from outside.
      if (sign > 0) {
        triangle(m, base, base + 1, base + 2);
        triangle(m, base, base + 2, base + 3);
      } else {
        triangle(m, base, base + 2, base + 1);
        triangle(m, base, base + 3, base + 2);
      }
    }
  }
  return m;
}

Mesh sphere(double r, int seg) {
  Mesh m;
  const int rings = std::max(seg / 2, 4);
  for (int i = 0; i <= rings; ++i) {
    const double th = kPi * i / rings;
    for (int j = 0; j <= seg; ++j) {
      const double ph = 2 * kPi * j / seg;
      const Vec3 n(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      vertex(m, r * n, n);
    }
  }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < seg; ++j) {
      const auto a = static_cast<std::uint32_t>(i * (seg + 1) + j), b = a + seg + 1;
      triangle(m, a, b, a + 1);
      triangle(m, a + 1, b, b + 1);
    }
  return m;
}

}  // namespace

Mesh linkMesh(const ReplayLink& link, int segments) {
  segments = std::max(segments, 6);
  if (link.shape == ReplayShape::kSphere || link.length_m < 1e-6)
    return sphere(std::max(link.radius_m, 0.01), segments);
  if (link.shape == ReplayShape::kBox)
    return box(link.centre_m, Vec3(link.length_m / 2, link.radius_m, link.radius_m));
  return cylinder(link.length_m, link.radius_m, segments);
}

}  // namespace aiauv::replay_mesh
