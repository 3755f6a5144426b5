#pragma once
// Triangle meshes of the replay's link bodies, in the link frame, shared by the glTF export and
// the video renderer so that both draw what the page draws (src/replay/viewer/viewer.js builds
// the same shapes with three.js): a cylinder along x from the origin to the length, a box about
// its centre, a sphere.
#include <cstdint>
#include <vector>

#include "aiauv/replay/replay_scene.hpp"

namespace aiauv::replay_mesh {

struct Mesh {
  std::vector<float> positions;   ///< x y z per vertex, link frame, m
  std::vector<float> normals;     ///< unit, per vertex
  std::vector<std::uint32_t> indices;  ///< three per triangle, counter-clockwise from outside
  std::size_t vertices() const { return positions.size() / 3; }
};

/// The body of a link; segments around the circumference of cylinders and spheres.
Mesh linkMesh(const ReplayLink& link, int segments = 24);

}  // namespace aiauv::replay_mesh
