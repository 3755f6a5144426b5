// `aiauv-sim schema KIND [--markdown SECTION]` (docs/cli.md): the JSON Schema of a kind of file,
// or the key table of one of its sections, as the readers declare them (aiauv/app/schema.hpp).
#include <iostream>
#include <memory>

#include "aiauv/app/exit_codes.hpp"
#include "aiauv/app/schema.hpp"
#include "cli/commands.hpp"

namespace aiauv::cli {
namespace {

struct SchemaCliOptions {
  std::string kind;
  std::string markdown;
};

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

void registerSchema(CLI::App& app, int& exit_status) {
  auto opts = std::make_shared<SchemaCliOptions>();
  std::vector<std::string> kinds;
  std::string help = "Print the JSON Schema of a kind of file:";
  for (const SchemaKind& k : schemaKinds()) {
    kinds.push_back(k.name);
    help += " " + k.name + " (" + k.what + ")";
  }
  CLI::App* cmd = app.add_subcommand("schema", help);
  cmd->add_option("kind", opts->kind, "The kind of file: " + joined(kinds))
      ->required()
      ->check(CLI::IsMember(kinds));
  cmd->add_option("--markdown", opts->markdown,
                  "Print the key table of one section instead (as in docs/)")
      ->type_name("SECTION");
  cmd->callback([opts, &exit_status]() {
    for (const SchemaKind& k : schemaKinds()) {
      if (k.name != opts->kind) continue;
      if (opts->markdown.empty()) {
        std::cout << k.json();
      } else if (!k.sections) {
        std::cerr << "error: schema " << k.name << ": --markdown: this kind has no key tables\n";
        exit_status = exit_code::kUsage;
        return;
      } else {
        const std::vector<std::string> sections = k.sections();
        bool known = false;
        for (const std::string& s : sections)
          known = known || s == opts->markdown;
        if (!known) {
          std::cerr << "error: schema " << k.name << ": --markdown: no section '" << opts->markdown
                    << "'; the sections are " << joined(sections) << "\n";
          exit_status = exit_code::kUsage;
          return;
        }
        std::cout << k.markdown(opts->markdown);
      }
      std::cout.flush();
      exit_status = std::cout ? exit_code::kOk : exit_code::kOutputError;
      return;
    }
  });
}

}  // namespace aiauv::cli
