// `aiauv-sim schema KIND`: a machine-readable description of a file format on stdout. KIND is
// `output`, the layout of the run files (system/output_layout.hpp, docs/output.md); each kind
// is one row of kKinds.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "aiauv/app/exit_codes.hpp"
#include "aiauv/system/output_layout.hpp"
#include "cli/commands.hpp"

namespace aiauv::cli {
namespace {

struct SchemaKind {
  const char* name;
  const char* what;
  std::string (*json)();
};

const std::vector<SchemaKind>& kinds() {
  static const std::vector<SchemaKind> k{
      {"output", "the run file's datasets, groups and attributes (docs/output.md)",
       &outputLayoutJson},
  };
  return k;
}

}  // namespace

void registerSchema(CLI::App& app, int& exit_status) {
  auto kind = std::make_shared<std::string>();
  std::vector<std::string> names;
  std::string help = "What to describe:";
  for (const SchemaKind& k : kinds()) {
    names.emplace_back(k.name);
    help += std::string(" ") + k.name + " (" + k.what + ")";
  }
  CLI::App* cmd =
      app.add_subcommand("schema", "Print the schema of a file format as JSON (docs/cli.md)");
  cmd->add_option("kind", *kind, help)->required()->check(CLI::IsMember(names));
  cmd->callback([kind, &exit_status] {
    for (const SchemaKind& k : kinds())
      if (*kind == k.name) std::cout << k.json();
    std::cout.flush();
    exit_status = std::cout ? exit_code::kOk : exit_code::kOutputError;
  });
}

}  // namespace aiauv::cli
