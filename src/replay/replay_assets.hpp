#pragma once
// The files the replay page is made of, embedded at build time (cmake/embed_replay_assets.cmake
// writes them into generated/replay_assets.cpp): the page template and the viewer script of
// src/replay/viewer/, and three.js (empty when the build found none).
namespace aiauv::replay_assets {

extern const char kViewerHtml[];
extern const char kViewerJs[];
extern const char kThreeJs[];
extern const char kThreeRevision[];

}  // namespace aiauv::replay_assets
