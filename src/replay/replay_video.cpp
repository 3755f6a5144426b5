// The software renderer of replay videos and its two writers. It draws what the page draws
// (src/replay/viewer/viewer.js), with the same framing, light and colours: z-buffered triangles
// of the link meshes (src/replay/link_mesh.cpp) with the page's hemisphere and directional
// light, lines for the grid, trail, arrows and frames, the translucent water surface, 2x2
// supersampled. Text is limited to the clock; a run that ended early gets a red band.
#include "aiauv/replay/replay_video.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "replay/link_mesh.hpp"

extern char** environ;

namespace aiauv {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFovDeg = 40.0;
constexpr int kSuper = 2;  // supersampling factor per axis
constexpr std::uint32_t kColours[] = {0xe8782a, 0x2b8cd6, 0x3bb273, 0xc04fd0,
                                      0xd6b12b, 0x20b8b0, 0xd64560, 0x8a8f98};
constexpr std::uint32_t kBackground = 0x10202c, kThrust = 0xffd23a, kTorque = 0xb070ff,
                        kSaturated = 0xff2a2a;

using Rgb = Eigen::Vector3d;  // 0..1

Rgb rgb(std::uint32_t c) {
  return Rgb(((c >> 16) & 255) / 255.0, ((c >> 8) & 255) / 255.0, (c & 255) / 255.0);
}

/// What frames the scene (as the page's bounds, centre, radius and size).
struct Framing {
  Vec3 lo, hi, centre;
  double radius = 0.5, size = 0.2, span = 1, grid_z = 0, surface_z = 0;
  double peak_force = 1e-12, peak_torque = 1e-12;  // largest |input|: the arrows' scale
  bool liquid = false;
};

Framing framing(const std::vector<ReplayRun>& runs) {
  Framing f;
  f.lo = Vec3::Constant(1e300);
  f.hi = Vec3::Constant(-1e300);
  double reach = 0.1;
  for (const ReplayRun& r : runs) {
    for (std::size_t i = 0; i + 2 < r.link_position.size(); i += 3)
      for (int c = 0; c < 3; ++c) {
        f.lo[c] = std::min(f.lo[c], r.link_position[i + c]);
        f.hi[c] = std::max(f.hi[c], r.link_position[i + c]);
      }
    double s = 0;
    for (const ReplayLink& l : r.links) {
      reach = std::max({reach, l.length_m, 2 * l.radius_m});
      s += std::max(l.length_m, 2 * l.radius_m);
    }
    f.size = std::max(f.size, s);
    for (std::size_t i = 0; i < r.thrust.size(); ++i) {
      const bool torque = r.actuators[i % r.actuators.size()].type == "torque";
      double& peak = torque ? f.peak_torque : f.peak_force;
      peak = std::max(peak, std::abs(r.thrust[i]));
    }
    f.liquid = f.liquid || r.liquid;
  }
  f.lo.array() -= reach;
  f.hi.array() += reach;
  f.centre = 0.5 * (f.lo + f.hi);
  f.radius = std::max(0.5 * (f.hi - f.lo).norm(), 0.5);
  double step = std::pow(10.0, std::floor(std::log10(f.radius / 3)));
  step *= f.radius / 3 / step >= 5 ? 5 : f.radius / 3 / step >= 2 ? 2 : 1;
  f.span = 24 * step;
  f.surface_z = std::max(0.0, f.hi.z());
  f.grid_z = f.lo.z() - 0.1 * f.radius;
  return f;
}

struct Camera {
  Vec3 eye, right, up, forward;
  double focal = 1;  // pixels per unit of x/z
  double cx = 0, cy = 0, near = 1e-3;
};

Camera camera(const Framing& f, const Vec3& target, const VideoOptions& o, int w, int h) {
  const double aspect = static_cast<double>(w) / h;
  const double half = kFovDeg / 2 * kPi / 180;
  const double distance = 0.95 * f.radius / std::tan(half) * std::max(1.0, 1.0 / aspect);
  const double az = o.azimuth_deg * kPi / 180, el = o.elevation_deg * kPi / 180;
  Camera c;
  c.eye = target + distance * Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                   std::sin(el));
  c.forward = (target - c.eye).normalized();
  c.right = c.forward.cross(Vec3::UnitZ()).normalized();
  c.up = c.right.cross(c.forward);
  c.focal = (h / 2.0) / std::tan(half);
  c.cx = w / 2.0;
  c.cy = h / 2.0;
  c.near = std::max(distance / 1000, 1e-3);
  return c;
}

/// A point in screen space: pixel x, y and the inverse depth (interpolates linearly).
struct Screen {
  double x, y, w;
  bool ok;
};

Screen project(const Camera& c, const Vec3& p) {
  const Vec3 d = p - c.eye;
  const double z = d.dot(c.forward);
  if (z < c.near) return {0, 0, 0, false};
  return {c.cx + c.focal * d.dot(c.right) / z, c.cy - c.focal * d.dot(c.up) / z, 1.0 / z, true};
}

class Canvas {
 public:
  Canvas(int w, int h, const Rgb& background) : w_(w), h_(h), colour_(w * h, background), depth_(w * h, 0.0) {}

  void triangle(const Screen& a, const Screen& b, const Screen& c, const Rgb& colour,
                double alpha = 1.0) {
    if (!a.ok || !b.ok || !c.ok) return;
    const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (std::abs(area) < 1e-12) return;
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x, b.x, c.x}))));
    const int x1 = std::min(w_ - 1, static_cast<int>(std::ceil(std::max({a.x, b.x, c.x}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y, b.y, c.y}))));
    const int y1 = std::min(h_ - 1, static_cast<int>(std::ceil(std::max({a.y, b.y, c.y}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        const double l0 = ((b.x - px) * (c.y - py) - (b.y - py) * (c.x - px)) / area;
        const double l1 = ((c.x - px) * (a.y - py) - (c.y - py) * (a.x - px)) / area;
        const double l2 = 1.0 - l0 - l1;
        if (l0 < 0 || l1 < 0 || l2 < 0) continue;
        const double wz = l0 * a.w + l1 * b.w + l2 * c.w;
        const int i = y * w_ + x;
        if (wz <= depth_[i]) continue;
        if (alpha >= 1.0) {
          depth_[i] = wz;
          colour_[i] = colour;
        } else {
          colour_[i] = (1 - alpha) * colour_[i] + alpha * colour;
        }
      }
  }

  /// A line of about `thickness` pixels, depth-tested (slightly in front of surfaces it lies on).
  void line(const Screen& a, const Screen& b, const Rgb& colour, double thickness) {
    if (!a.ok || !b.ok) return;
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const int steps = std::max(1, static_cast<int>(std::ceil(len)));
    const int r = std::max(0, static_cast<int>(thickness / 2));
    for (int s = 0; s <= steps; ++s) {
      const double f = static_cast<double>(s) / steps;
      const int x = static_cast<int>(a.x + f * (b.x - a.x)), y = static_cast<int>(a.y + f * (b.y - a.y));
      const double wz = (a.w + f * (b.w - a.w)) * 1.002;
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= w_ || yy >= h_) continue;
          const int i = yy * w_ + xx;
          if (wz < depth_[i]) continue;
          colour_[i] = colour;
        }
    }
  }

  void band(int y0, int y1, const Rgb& colour, double alpha) {
    for (int y = std::max(0, y0); y < std::min(h_, y1); ++y)
      for (int x = 0; x < w_; ++x) colour_[y * w_ + x] = (1 - alpha) * colour_[y * w_ + x] + alpha * colour;
  }
  void pixel(int x, int y, const Rgb& c) {
    if (x >= 0 && y >= 0 && x < w_ && y < h_) colour_[y * w_ + x] = c;
  }
  const Rgb& at(int x, int y) const { return colour_[y * w_ + x]; }

 private:
  int w_, h_;
  std::vector<Rgb> colour_;
  std::vector<double> depth_;
};

/// The page's light: hemisphere (sky white, ground 0x303a44, 0.75) and a directional 0.55.
Rgb shade(const Rgb& albedo, const Vec3& n) {
  static const Vec3 sun = Vec3(0.4, -0.6, 1.0).normalized();
  const Rgb ground = rgb(0x303a44);
  const double h = 0.5 * n.z() + 0.5;
  const Rgb light = 0.75 * (ground + h * (Rgb::Ones() - ground)) +
                    0.55 * std::max(0.0, n.dot(sun)) * Rgb::Ones();
  return albedo.cwiseProduct(light).cwiseMin(1.0);
}

struct Pose {
  Vec3 p;
  Quat q;
};

/// The frame at or before t and the fraction to the next (held after the end).
std::pair<std::size_t, double> frameAt(const ReplayRun& r, double t) {
  const std::vector<double>& time = r.time;
  if (t <= time.front()) return {0, 0.0};
  if (t >= time.back()) return {time.size() - 1, 0.0};
  const std::size_t b = static_cast<std::size_t>(std::upper_bound(time.begin(), time.end(), t) - time.begin());
  const std::size_t a = b - 1;
  return {a, (t - time[a]) / (time[b] - time[a])};
}

Pose linkPose(const ReplayRun& r, std::pair<std::size_t, double> at, int link) {
  const std::size_t k1 = std::min(at.first + 1, r.frames() - 1);
  const Vec3 p0 = r.linkPosition(at.first, link), p1 = r.linkPosition(k1, link);
  const Quat q0 = r.linkQuaternion(at.first, link).normalized();
  const Quat q1 = r.linkQuaternion(k1, link).normalized();
  return {p0 + at.second * (p1 - p0), q0.slerp(at.second, q1)};
}

double sampleAt(const std::vector<double>& v, std::size_t width, std::pair<std::size_t, double> at,
                std::size_t c) {
  const std::size_t frames = v.size() / width;
  const std::size_t k1 = std::min(at.first + 1, frames - 1);
  const double a = v[at.first * width + c], b = v[k1 * width + c];
  return a + at.second * (b - a);
}

/// 5 x 7 glyphs of the clock's characters, one row per byte (bit 4 the left column).
const std::array<std::uint8_t, 7>* glyph(char ch) {
  static const std::array<std::uint8_t, 7> digits[10] = {
      {14, 17, 19, 21, 25, 17, 14}, {4, 12, 4, 4, 4, 4, 14},   {14, 17, 1, 2, 4, 8, 31},
      {31, 2, 4, 2, 1, 17, 14},     {2, 6, 10, 18, 31, 2, 2},  {31, 16, 30, 1, 1, 17, 14},
      {6, 8, 16, 30, 17, 17, 14},   {31, 1, 2, 4, 8, 8, 8},    {14, 17, 17, 14, 17, 17, 14},
      {14, 17, 17, 15, 1, 2, 12}};
  static const std::array<std::uint8_t, 7> t = {8, 8, 28, 8, 8, 9, 6}, s = {0, 0, 14, 16, 14, 1, 30},
                                           eq = {0, 0, 31, 0, 31, 0, 0}, dot = {0, 0, 0, 0, 0, 12, 12},
                                           minus = {0, 0, 0, 31, 0, 0, 0}, space = {0, 0, 0, 0, 0, 0, 0};
  if (ch >= '0' && ch <= '9') return &digits[ch - '0'];
  switch (ch) {
    case 't': return &t;
    case 's': return &s;
    case '=': return &eq;
    case '.': return &dot;
    case '-': return &minus;
    default: return &space;
  }
}

void text(Canvas& c, int x, int y, int scale, const std::string& s, const Rgb& colour) {
  for (char ch : s) {
    const auto& g = *glyph(ch);
    for (int row = 0; row < 7; ++row)
      for (int col = 0; col < 5; ++col)
        if (g[row] & (16 >> col))
          for (int dy = 0; dy < scale; ++dy)
            for (int dx = 0; dx < scale; ++dx) c.pixel(x + col * scale + dx, y + row * scale + dy, colour);
    x += 6 * scale;
  }
}

struct Renderer {
  const std::vector<ReplayRun>& runs;
  VideoOptions options;
  Framing frame;
  std::vector<std::vector<replay_mesh::Mesh>> meshes;  // per run: per link, then the stripes
  std::vector<std::vector<int>> stripe_of;              // per run: the link of each stripe

  Renderer(const std::vector<ReplayRun>& r, const VideoOptions& o) : runs(r), options(o), frame(framing(r)) {
    for (const ReplayRun& run : runs) {
      meshes.emplace_back();
      for (const ReplayLink& l : run.links) meshes.back().push_back(replay_mesh::linkMesh(l, 20));
      stripe_of.emplace_back();
      for (int i = 0; i < run.numLinks(); ++i) {
        const ReplayLink& l = run.links[i];
        if (l.shape != ReplayShape::kCylinder || l.length_m < 1e-6) continue;
        ReplayLink stripe = l;  // as the page: 0.9 l x 0.5 r x 0.3 r on top, along x
        stripe.shape = ReplayShape::kBox;
        stripe.length_m = 0.9 * l.length_m;
        stripe.radius_m = 0.25 * l.radius_m;
        stripe.centre_m = Vec3(l.length_m / 2, 0, l.radius_m);
        replay_mesh::Mesh box = replay_mesh::linkMesh(stripe, 20);
        for (std::size_t v = 2; v < box.positions.size(); v += 3)  // height 0.3 r, not 0.5 r
          box.positions[v] = static_cast<float>(l.radius_m + (box.positions[v] - l.radius_m) * 0.6);
        meshes.back().push_back(box);
        stripe_of.back().push_back(i);
      }
    }
  }

  Vec3 target(double t) const {
    if (!options.follow || runs.empty()) return frame.centre;
    const ReplayRun& r = runs.front();
    return linkPose(r, frameAt(r, t), r.base_link).p;
  }

  Camera cameraAt(double t, int w, int h) const { return camera(frame, target(t), options, w, h); }

  VideoFrame render(double t) const {
    const int W = options.width * kSuper, H = options.height * kSuper;
    const Camera cam = cameraAt(t, W, H);
    Canvas canvas(W, H, rgb(kBackground));
    const double thin = kSuper, thick = 2 * kSuper;
    // Ground grid, 20 cells over the span, centred under the runs.
    const double step = frame.span / 24;
    const double gx = std::round(frame.centre.x() / step) * step, gy = std::round(frame.centre.y() / step) * step;
    for (int i = 0; i <= 24; ++i) {
      const double o = -frame.span / 2 + i * step;
      const Rgb c = rgb(i == 12 ? 0x4a6070 : 0x2a3c48);
      canvas.line(project(cam, {gx + o, gy - frame.span / 2, frame.grid_z}),
                  project(cam, {gx + o, gy + frame.span / 2, frame.grid_z}), c, thin);
      canvas.line(project(cam, {gx - frame.span / 2, gy + o, frame.grid_z}),
                  project(cam, {gx + frame.span / 2, gy + o, frame.grid_z}), c, thin);
    }
    for (std::size_t ri = 0; ri < runs.size(); ++ri) drawRun(canvas, cam, ri, t, thin, thick);
    if (frame.liquid) {  // the water surface, translucent, drawn last
      const double s = frame.span / 2, z = frame.surface_z;
      const Screen a = project(cam, {gx - s, gy - s, z}), b = project(cam, {gx + s, gy - s, z}),
                   c = project(cam, {gx + s, gy + s, z}), d = project(cam, {gx - s, gy + s, z});
      canvas.triangle(a, b, c, rgb(0x3a8fc0), 0.12);
      canvas.triangle(a, c, d, rgb(0x3a8fc0), 0.12);
    }
    // A red band at the bottom once a run that did not complete has ended.
    for (const ReplayRun& r : runs)
      if (r.status != "completed" && t >= r.time.back()) {
        canvas.band(H - 14 * kSuper, H, rgb(kSaturated), 0.85);
        break;
      }
    char clock[64];
    std::snprintf(clock, sizeof clock, "t = %.2f s", t);
    const int scale = 2 * kSuper;
    text(canvas, W - static_cast<int>(std::strlen(clock)) * 6 * scale - 8 * kSuper, 8 * kSuper, scale,
         clock, Rgb::Ones());
    VideoFrame out;
    out.width = options.width;
    out.height = options.height;
    out.rgb.resize(static_cast<std::size_t>(out.width) * out.height * 3);
    for (int y = 0; y < out.height; ++y)
      for (int x = 0; x < out.width; ++x) {
        Rgb sum = Rgb::Zero();
        for (int dy = 0; dy < kSuper; ++dy)
          for (int dx = 0; dx < kSuper; ++dx) sum += canvas.at(x * kSuper + dx, y * kSuper + dy);
        sum /= kSuper * kSuper;
        for (int c = 0; c < 3; ++c)
          out.rgb[(static_cast<std::size_t>(y) * out.width + x) * 3 + c] =
              static_cast<std::uint8_t>(std::lround(std::clamp(sum[c], 0.0, 1.0) * 255));
      }
    return out;
  }

  void drawRun(Canvas& canvas, const Camera& cam, std::size_t ri, double t, double thin,
               double thick) const {
    const ReplayRun& r = runs[ri];
    const Rgb colour = rgb(kColours[ri % 8]);
    const Rgb dry = colour + 0.45 * (Rgb::Ones() - colour);
    const auto at = frameAt(r, t);
    std::vector<Pose> poses;
    for (int i = 0; i < r.numLinks(); ++i) poses.push_back(linkPose(r, at, i));
    for (std::size_t mi = 0; mi < meshes[ri].size(); ++mi) {
      // Bodies first, then the dorsal stripes (in a darker shade) of the cylinders.
      const int i = mi < static_cast<std::size_t>(r.numLinks()) ? static_cast<int>(mi) : stripe_of[ri][mi - r.numLinks()];
      const replay_mesh::Mesh& m = meshes[ri][mi];
      const Mat3 R = poses[i].q.toRotationMatrix();
      std::vector<Screen> s(m.vertices());
      for (std::size_t v = 0; v < m.vertices(); ++v)
        s[v] = project(cam, poses[i].p + R * Vec3(m.positions[3 * v], m.positions[3 * v + 1],
                                                  m.positions[3 * v + 2]));
      const Rgb albedo = mi >= static_cast<std::size_t>(r.numLinks()) ? Rgb(0.55 * colour)
                         : r.links[i].in_fluid                         ? colour
                                                                       : dry;
      for (std::size_t k = 0; k + 2 < m.indices.size(); k += 3) {
        const std::uint32_t a = m.indices[k], b = m.indices[k + 1], c = m.indices[k + 2];
        const Vec3 n = R * Vec3(m.normals[3 * a] + m.normals[3 * b] + m.normals[3 * c],
                                m.normals[3 * a + 1] + m.normals[3 * b + 1] + m.normals[3 * c + 1],
                                m.normals[3 * a + 2] + m.normals[3 * b + 2] + m.normals[3 * c + 2])
                                   .normalized();
        canvas.triangle(s[a], s[b], s[c], shade(albedo, n));
      }
    }
    // Trail: the whole path faint, the part up to now in the run's colour.
    const Rgb faint = 0.75 * rgb(kBackground) + 0.25 * colour;
    for (std::size_t k = 1; k < r.frames(); ++k)
      canvas.line(project(cam, r.linkPosition(k - 1, r.base_link)),
                  project(cam, r.linkPosition(k, r.base_link)), k <= at.first ? colour : faint, thin);
    // Thrust arrows, scaled by the largest |u| of the runs as on the page.
    const std::size_t K = static_cast<std::size_t>(r.numActuators());
    for (std::size_t j = 0; j < K; ++j) {
      const ReplayActuator& a = r.actuators[j];
      const double u = sampleAt(r.thrust, K, at, j);
      const double mag = std::abs(u) / (a.type == "torque" ? frame.peak_torque : frame.peak_force);
      if (mag <= 1e-3) continue;
      const Mat3 R = poses[a.link].q.toRotationMatrix();
      const Vec3 o = poses[a.link].p + R * a.position_m;
      const Vec3 d = R * a.direction * (u < 0 ? -1.0 : 1.0);
      const double len = 0.35 * frame.size * mag;
      const Vec3 tip = o + len * d;
      const Rgb c = rgb(r.saturatedAt(at.first, static_cast<int>(j)) ? kSaturated
                        : a.type == "torque"                          ? kTorque
                                                                      : kThrust);
      canvas.line(project(cam, o), project(cam, tip), c, thick);
      const Vec3 side = (std::abs(d.z()) < 0.9 ? d.cross(Vec3::UnitZ()) : d.cross(Vec3::UnitX())).normalized();
      const double head = std::min(0.25 * len, 0.06 * frame.size);
      canvas.line(project(cam, tip), project(cam, tip - head * d + 0.5 * head * side), c, thick);
      canvas.line(project(cam, tip), project(cam, tip - head * d - 0.5 * head * side), c, thick);
    }
    // Link tasks: the reference as a faint frame, the link's frame solid, the set-point a cross.
    for (const ReplayTask& task : r.tasks) {
      if (task.link < 0) continue;
      const Pose& pose = poses[task.link];
      const std::size_t m = task.components.size();
      Vec3 ref_p = pose.p, set_p = pose.p;
      const Mat3 R = pose.q.toRotationMatrix();
      Vec3 rpy(std::atan2(R(2, 1), R(2, 2)), -std::asin(std::clamp(R(2, 0), -1.0, 1.0)),
               std::atan2(R(1, 0), R(0, 0)));
      bool has_position = false;
      static const char* const kNames[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
      for (std::size_t c = 0; c < m; ++c)
        for (int k = 0; k < 6; ++k)
          if (task.components[c] == kNames[k]) {
            const double ref = sampleAt(task.reference, m, at, c);
            if (k < 3) {
              ref_p[k] = ref;
              set_p[k] = sampleAt(task.setpoint, m, at, c);
              has_position = true;
            } else {
              rpy[k - 3] = ref;
            }
          }
      const Mat3 R_ref = (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
                          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
                             .toRotationMatrix();
      const Rgb axis_colour[3] = {Rgb(1, .25, .25), Rgb(.3, 1, .3), Rgb(.35, .55, 1)};
      for (int c = 0; c < 3; ++c) {
        canvas.line(project(cam, pose.p), project(cam, pose.p + 0.22 * frame.size * R.col(c)),
                    axis_colour[c], thin);
        canvas.line(project(cam, ref_p), project(cam, ref_p + 0.3 * frame.size * R_ref.col(c)),
                    0.45 * rgb(kBackground) + 0.55 * axis_colour[c], thin);
      }
      if (has_position && set_p.allFinite()) {
        const double s = 0.02 * frame.size;
        for (int c = 0; c < 3; ++c)
          canvas.line(project(cam, set_p - s * Vec3::Unit(c)), project(cam, set_p + s * Vec3::Unit(c)),
                      Rgb::Ones(), thin);
      }
    }
  }
};

double defaultSpeed(double span_s) { return std::max(1.0, span_s / 20.0); }

void appendU16(std::string& s, unsigned v) {
  s.push_back(static_cast<char>(v & 255));
  s.push_back(static_cast<char>((v >> 8) & 255));
}

/// GIF's variable-length LZW on 8-bit indices (min code size 8), in sub-blocks of <= 255 bytes.
void lzw(const std::vector<std::uint8_t>& pixels, std::string& out) {
  constexpr unsigned kClear = 256, kEnd = 257;
  std::vector<std::uint16_t> next(4096 * 256, 0);  // code of (prefix code, byte), 0 = none
  std::string data;
  unsigned bits = 0, nbits = 0, size = 9, max_code = kEnd;
  auto emit = [&](unsigned code) {
    bits |= code << nbits;
    nbits += size;
    while (nbits >= 8) {
      data.push_back(static_cast<char>(bits & 255));
      bits >>= 8;
      nbits -= 8;
    }
  };
  emit(kClear);
  int prefix = -1;
  for (std::uint8_t p : pixels) {
    if (prefix < 0) {
      prefix = p;
      continue;
    }
    const std::size_t key = static_cast<std::size_t>(prefix) * 256 + p;
    if (next[key]) {
      prefix = next[key];
      continue;
    }
    emit(static_cast<unsigned>(prefix));
    next[key] = static_cast<std::uint16_t>(++max_code);
    if (max_code >= (1u << size) && size < 12) ++size;
    if (max_code == 4095) {  // the table is full: start again
      emit(kClear);
      std::fill(next.begin(), next.end(), 0);
      size = 9;
      max_code = kEnd;
    }
    prefix = p;
  }
  if (prefix >= 0) emit(static_cast<unsigned>(prefix));
  emit(kEnd);
  if (nbits > 0) data.push_back(static_cast<char>(bits & 255));
  out.push_back(8);
  for (std::size_t i = 0; i < data.size(); i += 255) {
    const std::size_t n = std::min<std::size_t>(255, data.size() - i);
    out.push_back(static_cast<char>(n));
    out.append(data, i, n);
  }
  out.push_back(0);
}

/// Runs ffmpeg reading raw RGB frames on its stdin; the pid and the pipe's write end.
bool spawnFfmpeg(const std::vector<std::string>& args, pid_t& pid, int& in, std::string& error) {
  int fds[2];
  if (::pipe(fds) != 0) {
    error = std::strerror(errno);
    return false;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int rc = ::posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    error = rc == ENOENT ? "ffmpeg not found (apt-get install ffmpeg; bash scripts/setup.sh "
                           "installs it), or write a .gif"
                         : std::string("cannot start ffmpeg: ") + std::strerror(rc);
    return false;
  }
  in = fds[1];
  return true;
}

bool writeAll(int fd, const std::uint8_t* data, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, data, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    data += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

}  // namespace

std::vector<double> videoFrameTimes(const std::vector<ReplayRun>& runs, const VideoOptions& o) {
  double start = 1e300, end = -1e300;
  for (const ReplayRun& r : runs) {
    start = std::min(start, r.time.front());
    end = std::max(end, r.time.back());
  }
  start = std::max(start, o.t_min_s);
  end = std::min(end, o.t_max_s);
  if (!(end >= start))
    throw VideoOptionsError("the time window --tmin " + std::to_string(o.t_min_s) + " --tmax " +
                            std::to_string(o.t_max_s) + " holds no part of the runs");
  const double speed = o.speed > 0 ? o.speed : defaultSpeed(end - start);
  const double dt = speed / o.fps;
  std::vector<double> times;
  for (std::size_t k = 0;; ++k) {
    const double t = start + static_cast<double>(k) * dt;
    if (t > end + 1e-9 * std::max(1.0, end)) break;
    times.push_back(t);
  }
  if (times.back() < end - 1e-9 * std::max(1.0, end)) times.push_back(end);  // the end is shown
  return times;
}

VideoFrame renderReplayFrame(const std::vector<ReplayRun>& runs, double t, const VideoOptions& o) {
  return Renderer(runs, o).render(t);
}

bool projectReplayPoint(const std::vector<ReplayRun>& runs, double t, const VideoOptions& o,
                        const Vec3& p_world, double& x, double& y) {
  const Renderer r(runs, o);
  const Camera c = r.cameraAt(t, o.width, o.height);
  const Screen s = project(c, p_world);
  x = s.x;
  y = s.y;
  return s.ok;
}

std::string replayGif(const std::vector<ReplayRun>& runs, const VideoOptions& o) {
  const std::vector<double> times = videoFrameTimes(runs, o);
  const Renderer renderer(runs, o);
  std::vector<VideoFrame> frames;
  frames.reserve(times.size());
  for (double t : times) frames.push_back(renderer.render(t));
  // One palette for the whole video: the 256 most frequent colours at 5 bits per channel (of
  // up to 16 frames spread over the video); every pixel maps to the nearest of them.
  std::vector<std::uint32_t> histogram(1 << 15, 0);
  const std::size_t every = std::max<std::size_t>(1, frames.size() / 16);
  for (std::size_t f = 0; f < frames.size(); f += every)
    for (std::size_t i = 0; i < frames[f].rgb.size(); i += 3)
      ++histogram[(frames[f].rgb[i] >> 3) << 10 | (frames[f].rgb[i + 1] >> 3) << 5 | frames[f].rgb[i + 2] >> 3];
  std::vector<int> bins;
  for (int b = 0; b < (1 << 15); ++b)
    if (histogram[b]) bins.push_back(b);
  std::sort(bins.begin(), bins.end(), [&](int a, int b) { return histogram[a] > histogram[b]; });
  bins.resize(std::min<std::size_t>(bins.size(), 256));
  std::vector<std::array<int, 3>> palette;
  for (int b : bins) palette.push_back({(b >> 10 & 31) * 255 / 31, (b >> 5 & 31) * 255 / 31, (b & 31) * 255 / 31});
  while (palette.size() < 256) palette.push_back({0, 0, 0});
  std::vector<std::int16_t> nearest(1 << 15, -1);
  auto index = [&](int r, int g, int b) {
    const int bin = (r >> 3) << 10 | (g >> 3) << 5 | b >> 3;
    if (nearest[bin] < 0) {
      int best = 0;
      long best_d = 1L << 40;
      const int cr = (bin >> 10 & 31) * 255 / 31, cg = (bin >> 5 & 31) * 255 / 31, cb = (bin & 31) * 255 / 31;
      for (std::size_t p = 0; p < bins.size(); ++p) {
        const long d = 2L * (palette[p][0] - cr) * (palette[p][0] - cr) +
                       4L * (palette[p][1] - cg) * (palette[p][1] - cg) +
                       3L * (palette[p][2] - cb) * (palette[p][2] - cb);
        if (d < best_d) {
          best_d = d;
          best = static_cast<int>(p);
        }
      }
      nearest[bin] = static_cast<std::int16_t>(best);
    }
    return static_cast<std::uint8_t>(nearest[bin]);
  };
  std::string out = "GIF89a";
  appendU16(out, static_cast<unsigned>(o.width));
  appendU16(out, static_cast<unsigned>(o.height));
  out.push_back(static_cast<char>(0xF7));  // global colour table of 256 entries
  out.push_back(0);
  out.push_back(0);
  for (const auto& c : palette)
    for (int v : c) out.push_back(static_cast<char>(v));
  out += std::string("\x21\xFF\x0BNETSCAPE2.0\x03\x01\x00\x00\x00", 19);  // loop forever
  const unsigned delay_cs = static_cast<unsigned>(std::lround(100.0 / o.fps));
  std::vector<std::uint8_t> indices(static_cast<std::size_t>(o.width) * o.height);
  for (const VideoFrame& f : frames) {
    out += std::string("\x21\xF9\x04\x04", 4);  // graphic control: no disposal
    appendU16(out, std::max(1u, delay_cs));
    out.push_back(0);
    out.push_back(0);
    out.push_back(0x2C);
    appendU16(out, 0);
    appendU16(out, 0);
    appendU16(out, static_cast<unsigned>(f.width));
    appendU16(out, static_cast<unsigned>(f.height));
    out.push_back(0);
    for (std::size_t i = 0; i < indices.size(); ++i)
      indices[i] = index(f.rgb[3 * i], f.rgb[3 * i + 1], f.rgb[3 * i + 2]);
    lzw(indices, out);
  }
  out.push_back(0x3B);
  return out;
}

bool writeReplayMp4(const std::vector<ReplayRun>& runs, const VideoOptions& options,
                    const std::string& path, std::string& error) {
  VideoOptions o = options;
  o.width -= o.width % 2;  // yuv420p needs even sizes
  o.height -= o.height % 2;
  const std::vector<double> times = videoFrameTimes(runs, o);
  const std::filesystem::path target(path);
  const std::string tmp = (target.parent_path() / (target.stem().string() + ".tmp-" +
                                                   std::to_string(::getpid()) + ".mp4")).string();
  char fps[32];
  std::snprintf(fps, sizeof fps, "%g", o.fps);
  const std::vector<std::string> args = {
      "ffmpeg", "-nostdin", "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo",
      "-pix_fmt", "rgb24", "-s", std::to_string(o.width) + "x" + std::to_string(o.height), "-r", fps,
      "-i", "pipe:0", "-c:v", "libx264", "-preset", "medium", "-crf", "20", "-pix_fmt", "yuv420p",
      "-movflags", "+faststart", tmp};
  pid_t pid = 0;
  int in = -1;
  if (!spawnFfmpeg(args, pid, in, error)) return false;
  struct sigaction ignore {}, previous {};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);  // ffmpeg dying must not kill us mid-write
  const Renderer renderer(runs, o);
  bool written = true;
  for (double t : times) {
    const VideoFrame f = renderer.render(t);
    if (!writeAll(in, f.rgb.data(), f.rgb.size())) {
      written = false;
      break;
    }
  }
  ::close(in);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  ::sigaction(SIGPIPE, &previous, nullptr);
  if (!written || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    error = "ffmpeg failed (exit status " +
            std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status)) +
            "; its messages are above)";
    std::remove(tmp.c_str());
    return false;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    error = std::strerror(errno);
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

}  // namespace aiauv
