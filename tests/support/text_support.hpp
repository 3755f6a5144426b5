#pragma once
// Small text functions shared by tests (defined in sim_support.cpp).
#include <string>
#include <vector>

namespace aiauv::test {

/// An open-loop scenario far longer than any test (10^4 s of simulated time at ~100x real time,
/// 10 Hz output in chunks of 16), for tests that interrupt or kill a run in progress.
std::string longOpenLoopScenario();
/// The lines of text, without their newlines.
std::vector<std::string> splitLines(const std::string& text);

}  // namespace aiauv::test
