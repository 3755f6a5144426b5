#pragma once
// The schemas `aiauv-sim schema KIND` prints (docs/cli.md): for each kind of file, its JSON
// Schema and the key tables of its declared sections, both generated from the declarations the
// readers use (src/app/config_schema.hpp). A kind is one entry of schemaKinds()
// (src/app/schema_kinds.cpp).
#include <functional>
#include <string>
#include <vector>

namespace aiauv {

struct SchemaKind {
  std::string name;  ///< the command's argument: "scenario"
  std::string what;  ///< one line for the help text
  /// The JSON Schema document (draft 2020-12), as text.
  std::function<std::string()> json;
  /// The sections that have a generated key table, in document order (built when asked: every
  /// command line has the kinds, few ask for their tables); none for a kind without tables.
  std::function<std::vector<std::string>()> sections;
  /// The markdown key table of one of `sections` (docs/*.md hold these tables verbatim).
  std::function<std::string(const std::string& section)> markdown;
};

/// Every kind, in the order the help text lists them.
const std::vector<SchemaKind>& schemaKinds();

}  // namespace aiauv
