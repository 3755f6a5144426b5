// glTF 2.0 binary (.glb) of a replay scene: one node per link carrying its body's mesh, one
// animation with a LINEAR translation and rotation sampler per node at the frame times
// (glTF spec 2.0: accessors of float32, rotations as unit x y z w quaternions).
#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "aiauv/replay/replay_export.hpp"
#include "replay/json_text.hpp"
#include "replay/link_mesh.hpp"

namespace aiauv {
namespace {

using replay_json::number;
using replay_json::quoted;

constexpr int kFloat = 5126, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;
constexpr std::uint32_t kRunColours[] = {0xe8782a, 0x2b8cd6, 0x3bb273, 0xc04fd0};

/// The binary chunk and the JSON lists that describe it, grown together.
struct Builder {
  std::string bin;
  std::string views, accessors;
  int view_count = 0, accessor_count = 0;

  int view(const void* data, std::size_t bytes, int target) {
    while (bin.size() % 4) bin.push_back('\0');
    const std::size_t offset = bin.size();
    bin.append(static_cast<const char*>(data), bytes);
    views += std::string(view_count ? "," : "") + "{\"buffer\":0,\"byteOffset\":" +
             std::to_string(offset) + ",\"byteLength\":" + std::to_string(bytes) +
             (target ? ",\"target\":" + std::to_string(target) : "") + "}";
    return view_count++;
  }

  int accessor(int view, int component, std::size_t count, const char* type,
               const std::string& bounds = "") {
    accessors += std::string(accessor_count ? "," : "") + "{\"bufferView\":" +
                 std::to_string(view) + ",\"componentType\":" + std::to_string(component) +
                 ",\"count\":" + std::to_string(count) + ",\"type\":\"" + type + "\"" + bounds +
                 "}";
    return accessor_count++;
  }

  int floats(const std::vector<float>& v, const char* type, int width, int target,
             bool with_bounds) {
    std::string bounds;
    if (with_bounds && !v.empty()) {  // required for POSITION and animation inputs
      std::vector<float> lo(v.begin(), v.begin() + width), hi = lo;
      for (std::size_t i = 0; i < v.size(); ++i) {
        lo[i % width] = std::min(lo[i % width], v[i]);
        hi[i % width] = std::max(hi[i % width], v[i]);
      }
      auto list = [](const std::vector<float>& x) {
        std::string s = "[";
        for (std::size_t i = 0; i < x.size(); ++i) s += (i ? "," : "") + number(x[i]);
        return s + "]";
      };
      bounds = ",\"min\":" + list(lo) + ",\"max\":" + list(hi);
    }
    const int bv = view(v.data(), v.size() * sizeof(float), target);
    return accessor(bv, kFloat, v.size() / width, type, bounds);
  }
};

std::string colourFactor(std::uint32_t rgb, bool light) {
  // glTF base colours are linear; the page's colours are sRGB.
  auto linear = [light](unsigned c) {
    double s = c / 255.0;
    if (light) s = s + 0.45 * (1.0 - s);
    return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
  };
  return "[" + number(linear((rgb >> 16) & 255)) + "," + number(linear((rgb >> 8) & 255)) + "," +
         number(linear(rgb & 255)) + ",1]";
}

void appendU32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 255));
}

}  // namespace

std::string replayGlb(const ReplayRun& run) {
  Builder b;
  const int links = run.numLinks();
  const std::size_t frames = run.frames();
  std::string meshes, nodes, scene_nodes, samplers, channels;
  for (int i = 0; i < links; ++i) {
    const replay_mesh::Mesh m = replay_mesh::linkMesh(run.links[i]);
    const int pos = b.floats(m.positions, "VEC3", 3, kArrayBuffer, true);
    const int nor = b.floats(m.normals, "VEC3", 3, kArrayBuffer, false);
    const int idx = b.accessor(b.view(m.indices.data(), m.indices.size() * 4, kElementArrayBuffer),
                               kUnsignedInt, m.indices.size(), "SCALAR");
    meshes += std::string(i ? "," : "") + "{\"name\":" + quoted(run.links[i].name) +
              ",\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(pos) +
              ",\"NORMAL\":" + std::to_string(nor) + "},\"indices\":" + std::to_string(idx) +
              ",\"material\":" + std::to_string(run.links[i].in_fluid ? 0 : 1) + "}]}";
  }
  // Times as float32, strictly increasing as glTF requires (a last sample closer to the one
  // before than float32 resolves moves up by one unit in the last place).
  std::vector<float> times(frames);
  for (std::size_t k = 0; k < frames; ++k) {
    times[k] = static_cast<float>(run.time[k]);
    if (k > 0 && !(times[k] > times[k - 1]))
      times[k] = std::nextafter(times[k - 1], std::numeric_limits<float>::infinity());
  }
  const int input = b.floats(times, "SCALAR", 1, 0, true);
  for (int i = 0; i < links; ++i) {
    std::vector<float> t(frames * 3), r(frames * 4);
    for (std::size_t k = 0; k < frames; ++k) {
      const Vec3 p = run.linkPosition(k, i);
      const Quat q = run.linkQuaternion(k, i).normalized();
      for (int c = 0; c < 3; ++c) t[3 * k + c] = static_cast<float>(p[c]);
      r[4 * k] = static_cast<float>(q.x());
      r[4 * k + 1] = static_cast<float>(q.y());
      r[4 * k + 2] = static_cast<float>(q.z());
      r[4 * k + 3] = static_cast<float>(q.w());
    }
    const int tr = b.floats(t, "VEC3", 3, 0, false), ro = b.floats(r, "VEC4", 4, 0, false);
    auto list = [](const float* v, int n) {
      std::string s = "[";
      for (int c = 0; c < n; ++c) s += (c ? "," : "") + number(v[c]);
      return s + "]";
    };
    nodes += std::string(i ? "," : "") + "{\"name\":" + quoted(run.links[i].name) +
             ",\"mesh\":" + std::to_string(i) + ",\"translation\":" + list(&t[0], 3) +
             ",\"rotation\":" + list(&r[0], 4) + "}";
    scene_nodes += std::string(i ? "," : "") + std::to_string(i);
    samplers += std::string(i ? "," : "") + "{\"input\":" + std::to_string(input) +
                ",\"output\":" + std::to_string(tr) + ",\"interpolation\":\"LINEAR\"},{\"input\":" +
                std::to_string(input) + ",\"output\":" + std::to_string(ro) +
                ",\"interpolation\":\"LINEAR\"}";
    channels += std::string(i ? "," : "") + "{\"sampler\":" + std::to_string(2 * i) +
                ",\"target\":{\"node\":" + std::to_string(i) + ",\"path\":\"translation\"}}," +
                "{\"sampler\":" + std::to_string(2 * i + 1) + ",\"target\":{\"node\":" +
                std::to_string(i) + ",\"path\":\"rotation\"}}";
  }
  while (b.bin.size() % 4) b.bin.push_back('\0');
  std::string extras = "{\"run\":" + quoted(run.name) + ",\"file\":" + quoted(run.file) +
                       ",\"status\":" + quoted(run.status) + ",\"status_message\":" +
                       quoted(run.status_message) + ",\"end_time_s\":" + number(run.end_time_s) +
                       ",\"recorded_samples\":" + std::to_string(run.recorded_samples) +
                       ",\"stride\":" + std::to_string(run.stride) + "}";
  const std::uint32_t colour = kRunColours[0];
  std::string json =
      "{\"asset\":{\"version\":\"2.0\",\"generator\":\"aiauv-sim view\"},\"scene\":0,"
      "\"scenes\":[{\"name\":" + quoted(run.name) + ",\"nodes\":[" + scene_nodes +
      "],\"extras\":" + extras + "}],\"nodes\":[" + nodes + "],\"meshes\":[" + meshes +
      "],\"materials\":[{\"name\":\"in_fluid\",\"pbrMetallicRoughness\":{\"baseColorFactor\":" +
      colourFactor(colour, false) + ",\"metallicFactor\":0,\"roughnessFactor\":0.7}},"
      "{\"name\":\"out_of_fluid\",\"pbrMetallicRoughness\":{\"baseColorFactor\":" +
      colourFactor(colour, true) + ",\"metallicFactor\":0,\"roughnessFactor\":0.7}}],"
      "\"animations\":[{\"name\":" + quoted(run.name) + ",\"samplers\":[" + samplers +
      "],\"channels\":[" + channels + "]}],\"buffers\":[{\"byteLength\":" +
      std::to_string(b.bin.size()) + "}],\"bufferViews\":[" + b.views + "],\"accessors\":[" +
      b.accessors + "]}";
  while (json.size() % 4) json.push_back(' ');
  std::string out;
  out.reserve(28 + json.size() + b.bin.size());
  appendU32(out, 0x46546C67u);  // "glTF"
  appendU32(out, 2);
  appendU32(out, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + b.bin.size()));
  appendU32(out, static_cast<std::uint32_t>(json.size()));
  appendU32(out, 0x4E4F534Au);  // "JSON"
  out += json;
  appendU32(out, static_cast<std::uint32_t>(b.bin.size()));
  appendU32(out, 0x004E4942u);  // "BIN"
  out += b.bin;
  return out;
}

}  // namespace aiauv
