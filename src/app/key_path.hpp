#pragma once
// Key paths into a scenario ("controller.gains.phi", "robot.links[2].mass_kg"), one grammar for
// `--set` and for the axes of a sweep (docs/scenario.md, docs/sweeps.md): keys separated by
// '.', list indices in brackets. An index is decimal digits (at most 9), or `*` (every element)
// where the caller allows it. At most kMaxKeyPathChars characters and kMaxKeyPathSegments
// segments, so that recursion and messages stay small whatever a command line holds.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace aiauv::app {

constexpr std::size_t kMaxKeyPathSegments = 32;
constexpr std::size_t kMaxKeyPathChars = 1024;

struct KeyPathSegment {
  static constexpr long kEveryElement = -1;  ///< the index of `[*]`
  std::string key;                           ///< a map key; empty for a list index
  long index = kEveryElement;
  bool isIndex() const { return key.empty(); }
  bool isEveryElement() const { return key.empty() && index == kEveryElement; }
};

/// Why a key path is refused: malformed (what() says why, e.g. "missing ']'"), or beyond the
/// bounds (what() is the whole message, "key path too long: ...").
class KeyPathError : public std::invalid_argument {
 public:
  enum class Kind { kMalformed, kTooLong, kTooDeep };
  KeyPathError(Kind kind, const std::string& what) : std::invalid_argument(what), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

enum class Wildcard { kRefused, kAllowed };

/// The segments of path. Throws KeyPathError.
std::vector<KeyPathSegment> parseKeyPath(const std::string& path,
                                         Wildcard wildcard = Wildcard::kRefused);

/// The text of the first n segments ("robot.links[2]", "links[*]"); all of them by default.
std::string keyPathText(const std::vector<KeyPathSegment>& segments,
                        std::size_t n = std::string::npos);

/// A section of a scenario that may be a file reference, and what the file holds (for
/// messages): robot, controller_robot, controller, kinematic_control.
struct FileSection {
  std::string key;
  std::string holds;  ///< "robot", "controller", "kinematic-control"
};
const std::vector<FileSection>& fileSections();
/// The file section named key, or nullptr.
const FileSection* findFileSection(const std::string& key);

}  // namespace aiauv::app
