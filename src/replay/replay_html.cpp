// The replay page: the template of src/replay/viewer/viewer.html with three.js, the viewer
// script and the scene as JSON put in. Per-frame arrays travel as base64 of little-endian
// binary (float32 for poses and signals, float64 for the times): a third of the size of decimal
// text and decoded by the page in milliseconds.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "aiauv/replay/replay_export.hpp"
#include "replay/json_text.hpp"
#include "replay/replay_assets.hpp"

namespace aiauv {
namespace {

using replay_json::base64;
using replay_json::quoted;
using replay_json::number;

template <typename T, typename In>
std::string packed(const std::vector<In>& values) {
  static_assert(sizeof(float) == 4 && sizeof(double) == 8, "IEEE floats");
  std::string bytes(values.size() * sizeof(T), '\0');
  for (std::size_t i = 0; i < values.size(); ++i) {
    const T v = static_cast<T>(values[i]);
    std::memcpy(&bytes[i * sizeof(T)], &v, sizeof(T));  // little-endian hosts only (x86, arm)
  }
  return quoted(base64(bytes));
}

std::string vec3(const Vec3& v) {
  return "[" + number(v.x()) + "," + number(v.y()) + "," + number(v.z()) + "]";
}

std::string strings(const std::vector<std::string>& list) {
  std::string out = "[";
  for (std::size_t i = 0; i < list.size(); ++i) out += (i ? "," : "") + quoted(list[i]);
  return out + "]";
}

const char* shapeName(ReplayShape s) {
  switch (s) {
    case ReplayShape::kBox: return "box";
    case ReplayShape::kSphere: return "sphere";
    case ReplayShape::kCylinder: break;
  }
  return "cylinder";
}

std::string runJson(const ReplayRun& r) {
  std::string o = "{";
  o += "\"name\":" + quoted(r.name) + ",\"file\":" + quoted(r.file) + ",\"robot\":" +
       quoted(r.robot) + ",\"controller\":" + quoted(r.controller) + ",\"status\":" +
       quoted(r.status) + ",\"message\":" + quoted(r.status_message) + ",\"end_time\":" +
       number(r.end_time_s) + ",\"duration\":" + number(r.duration_s) +
       ",\"recorded_samples\":" + std::to_string(r.recorded_samples) + ",\"stride\":" +
       std::to_string(r.stride) + ",\"output_rate_hz\":" + number(r.output_rate_hz) +
       ",\"liquid\":" + (r.liquid ? "true" : "false") + ",\"base_link\":" +
       std::to_string(r.base_link) + ",\"notes\":" + strings(r.notes) + ",\"links\":[";
  for (int i = 0; i < r.numLinks(); ++i) {
    const ReplayLink& l = r.links[i];
    o += std::string(i ? "," : "") + "{\"name\":" + quoted(l.name) + ",\"parent\":" +
         std::to_string(l.parent) + ",\"shape\":\"" + shapeName(l.shape) + "\",\"length\":" +
         number(l.length_m) + ",\"radius\":" + number(l.radius_m) + ",\"centre\":" +
         vec3(l.centre_m) + ",\"in_fluid\":" + (l.in_fluid ? "true" : "false") + "}";
  }
  o += "],\"actuators\":[";
  for (int j = 0; j < r.numActuators(); ++j) {
    const ReplayActuator& a = r.actuators[j];
    o += std::string(j ? "," : "") + "{\"name\":" + quoted(a.name) + ",\"type\":" +
         quoted(a.type) + ",\"link\":" + std::to_string(a.link) + ",\"position\":" +
         vec3(a.position_m) + ",\"direction\":" + vec3(a.direction) + ",\"limit\":" +
         number(a.limit) + "}";
  }
  o += "],\"frames\":" + std::to_string(r.frames());
  o += ",\"time\":" + packed<double>(r.time);
  o += ",\"position\":" + packed<float>(r.link_position);
  o += ",\"quaternion\":" + packed<float>(r.link_quaternion);
  o += ",\"thrust\":" + packed<float>(r.thrust);
  o += ",\"saturated\":" + quoted(base64(std::string(r.saturated.begin(), r.saturated.end())));
  o += ",\"tasks\":[";
  for (std::size_t i = 0; i < r.tasks.size(); ++i) {
    const ReplayTask& t = r.tasks[i];
    o += std::string(i ? "," : "") + "{\"name\":" + quoted(t.name) + ",\"type\":" +
         quoted(t.type) + ",\"link\":" + std::to_string(t.link) + ",\"components\":" +
         strings(t.components) + ",\"units\":" + strings(t.units) + ",\"value\":" +
         packed<float>(t.value) + ",\"setpoint\":" + packed<float>(t.setpoint) +
         ",\"reference\":" + packed<float>(t.reference) + ",\"error\":" +
         packed<float>(t.error) + "}";
  }
  return o + "]}";
}

/// Replaces the one occurrence of marker in the template (an error if there is none).
void fill(std::string& page, const std::string& marker, const std::string& text) {
  const std::size_t at = page.find(marker);
  if (at == std::string::npos)
    throw std::logic_error("replay page template has no " + marker);
  page.replace(at, marker.size(), text);
}

std::string htmlEscaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

}  // namespace

bool replayHtmlAvailable() { return replay_assets::kThreeJs[0] != '\0'; }

std::string replayThreeRevision() { return replay_assets::kThreeRevision; }

std::string replaySceneJson(const std::vector<ReplayRun>& runs) {
  std::string o = "{\"format\":\"aiauv-replay\",\"version\":1,\"runs\":[";
  for (std::size_t i = 0; i < runs.size(); ++i) o += (i ? "," : "") + runJson(runs[i]);
  return o + "]}";
}

std::string replayHtml(const std::vector<ReplayRun>& runs) {
  if (!replayHtmlAvailable())
    throw std::runtime_error("this aiauv-sim was built without three.js, so it cannot write HTML "
                             "replays: install Debian's libjs-three (bash scripts/setup.sh) and "
                             "rebuild");
  std::string title;
  for (const ReplayRun& r : runs) title += (title.empty() ? "" : " vs ") + r.name;
  // Fill the small markers first: three.js and the data could contain marker-like text.
  std::string page = replay_assets::kViewerHtml;
  fill(page, "@AIAUV_TITLE@", htmlEscaped(title + " - aiauv-sim replay"));
  const std::string parts[] = {"@AIAUV_SCENE_JSON@", "@AIAUV_THREE_JS@", "@AIAUV_VIEWER_JS@"};
  const std::size_t scene_at = page.find(parts[0]), three_at = page.find(parts[1]),
                    viewer_at = page.find(parts[2]);
  if (scene_at == std::string::npos || three_at == std::string::npos ||
      viewer_at == std::string::npos || !(scene_at < three_at && three_at < viewer_at))
    throw std::logic_error("replay page template: markers missing or out of order");
  const std::string json = replaySceneJson(runs);
  std::string out;
  out.reserve(page.size() + json.size() + std::strlen(replay_assets::kThreeJs) +
              std::strlen(replay_assets::kViewerJs));
  out.append(page, 0, scene_at);
  out += json;
  out.append(page, scene_at + parts[0].size(), three_at - scene_at - parts[0].size());
  out += replay_assets::kThreeJs;
  out.append(page, three_at + parts[1].size(), viewer_at - three_at - parts[1].size());
  out += replay_assets::kViewerJs;
  out.append(page, viewer_at + parts[2].size(), std::string::npos);
  return out;
}

}  // namespace aiauv
