#pragma once
// The files `aiauv-sim view` writes from replay scenes (docs/replay.md): a self-contained HTML
// page (three.js and the viewer inside, the scene as JSON), a binary glTF 2.0 file (.glb) with
// one node per link and one animation, and the bytes of both for the caller to write.
#include <string>
#include <vector>

#include "aiauv/replay/replay_scene.hpp"

namespace aiauv {

/// Whether this build embeds three.js (found at configure time: Debian's libjs-three); without
/// it replayHtml throws.
bool replayHtmlAvailable();
/// The three.js revision embedded ("111"), or empty.
std::string replayThreeRevision();

/// The replay page of one or more runs, overlaid (each in its own colour) on one time axis.
std::string replayHtml(const std::vector<ReplayRun>& runs);

/// The scene as JSON (the page's data; also what the tests read).
std::string replaySceneJson(const std::vector<ReplayRun>& runs);

/// A glTF 2.0 binary of one run: a node per link (its body as a mesh), one animation with a
/// translation and a rotation channel per node at the run's frame times.
std::string replayGlb(const ReplayRun& run);

}  // namespace aiauv
