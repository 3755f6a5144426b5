#pragma once
// The declared keys of a study file (docs/sweeps.md): its top level, an axis and a zip group,
// each key once (io/config_schema.hpp). loadStudy checks and reads the keys by these
// declarations; `aiauv-sim schema study` prints them as a JSON Schema and the key tables of
// docs/sweeps.md.
#include <string>
#include <vector>

#include "aiauv/app/study.hpp"
#include "io/config_schema.hpp"

namespace aiauv::app {

/// What a study's readers consult besides their own keys.
struct StudyReadContext {
  std::string file;  ///< the study file: a relative `scenario` is relative to its directory
};

template <typename S>
using StudySection = io::SectionSchema<S, StudyReadContext>;

// Plausibility ranges of a study.
constexpr int kMaxStudySamples = 10000000;
constexpr int kMaxRangeCount = 100000;      ///< linspace, logspace: values per axis
constexpr double kMaxAxisParameter = 1e12;  ///< range ends, distribution parameters

const StudySection<Study>& studyTopLevelSchema();
/// An element of `axes` (or of a zip group) that is not a zip group.
const StudySection<StudyAxisKey>& studyAxisSchema();
/// An element of `axes` that zips axes together.
const StudySection<StudyAxis>& studyZipSchema();

/// Every declared section in the order of docs/sweeps.md ("top" is the top level).
std::vector<io::SectionInfo> studySections();

/// The JSON Schema (draft 2020-12) of a study file.
io::Json studyJsonSchema();

}  // namespace aiauv::app
