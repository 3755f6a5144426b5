#pragma once
// Subcommands of aiauv-sim. Each registers its options on the app and returns the exit code
// through the callback it installs (see main.cpp for the error-to-exit-code mapping).
#include <CLI/CLI.hpp>

namespace aiauv::cli {

/// `aiauv-sim inspect ROBOT.yaml --state STATE.yaml [--json]`
void registerInspect(CLI::App& app, int& exit_status);
/// `aiauv-sim run SCENARIO.yaml [--set k=v]... [-o OUT.h5] [-q]`
void registerRun(CLI::App& app, int& exit_status, int argc, char** argv);
/// `aiauv-sim validate SCENARIO.yaml [--set k=v]...`
void registerValidate(CLI::App& app, int& exit_status);
/// `aiauv-sim summary RUN.h5... [--format markdown|csv] [--csv FILE] [--segments]`
void registerSummary(CLI::App& app, int& exit_status);
/// `aiauv-sim compare A.h5 B.h5 [--rtol R] [--atol A] [--datasets P...]`
void registerCompare(CLI::App& app, int& exit_status);

/// `aiauv-sim sweep STUDY.yaml [-o DIR] [--jobs N] [--plan DIR]`, `sweep --collect DIR`
void registerSweep(CLI::App& app, int& exit_status);

/// `aiauv-sim view RUN.h5... [-o OUT.html|.glb|.gif|.mp4]` (docs/replay.md)
void registerView(CLI::App& app, int& exit_status);

/// `aiauv-sim schema KIND [--markdown SECTION]`: the JSON Schema of scenario files, the layout
/// of run files (kind `output`)
void registerSchema(CLI::App& app, int& exit_status);

}  // namespace aiauv::cli
