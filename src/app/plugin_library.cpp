#include "app/plugin_library.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "app/fnv1a.hpp"
#include "io/input_file.hpp"

namespace aiauv::app {
namespace fs = std::filesystem;

namespace {

std::string buildText(const PluginBuildInfo& b) {
  std::ostringstream out;
  out << (b.standard_library == 1   ? "libstdc++ (cxx11 ABI " + std::to_string(b.cxx11_abi) + ")"
          : b.standard_library == 2 ? std::string("libc++")
                                    : std::string("another standard library"))
      << ", Eigen " << b.eigen_version / 10000 << "." << b.eigen_version / 100 % 100 << "."
      << b.eigen_version % 100 << " aligned to " << b.eigen_max_align_bytes << " bytes";
  return out.str();
}

/// The library's path: absolute as is, relative to the directory of the file holding the key.
std::string resolveLibrary(const io::YamlNode& node) {
  const std::string ref = node.asNonEmptyString();
  fs::path path(ref);
  if (path.is_relative()) path = fs::path(node.file()).parent_path() / path;
  std::error_code ec;
  const std::string abs = fs::absolute(path, ec).lexically_normal().string();
  if (!io::entryExists(abs))
    node.fail("plug-in library '" + ref + "' not found (searched: " + abs + ")");
  if (!fs::is_regular_file(abs, ec))
    node.fail("plug-in library '" + ref + "' is not a regular file: " + abs);
  return abs;
}

std::string valueCountText(int nv) {
  return std::to_string(nv) + " values (6 + n = 6 + " + std::to_string(nv - 6) + ")";
}

/// The values of one declared parameter, from its node (or its default).
VecX readParameter(const PluginParameter& p, const std::optional<io::YamlNode>& node, int nv) {
  const int size = p.size == PluginParameterSize::kPerComponent ? nv : 1;
  if (!node) return VecX::Constant(size, p.default_value);
  if (node->isSequence()) {
    if (p.size == PluginParameterSize::kScalar)
      node->fail("expected one number, got " + node->describe());
    if (static_cast<int>(node->size()) != nv)
      node->fail("expected a number or " + valueCountText(nv) + ", got " + node->describe());
    VecX out(nv);
    for (int i = 0; i < nv; ++i)
      out[i] = node->at(static_cast<size_t>(i)).asDoubleInRange(p.min, p.max);
    return out;
  }
  return VecX::Constant(size, node->asDoubleInRange(p.min, p.max));
}

}  // namespace

std::string currentExceptionText() {
  try {
    throw;
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "an exception that is not a std::exception";
  }
}

OpenedPluginLibrary openPluginLibrary(const io::YamlNode& library_node, const char* symbol,
                                      const char* header, VelocityLawPluginRecord& rec,
                                      const char* older_symbol) {
  rec.reference = library_node.asNonEmptyString();
  rec.library = resolveLibrary(library_node);
  // RTLD_NOW: an unresolved symbol is an error here, not a crash during the run. RTLD_LOCAL:
  // the plug-in's symbols stay its own.
  ::dlerror();
  void* handle = ::dlopen(rec.library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = ::dlerror();
    library_node.fail("cannot load plug-in library " + rec.library + ": " +
                      (why ? why : "unknown dlopen error"));
  }
  OpenedPluginLibrary out;
  out.library = std::shared_ptr<void>(handle, [](void* h) { ::dlclose(h); });
  ::dlerror();
  out.symbol = symbol;
  out.entry = ::dlsym(handle, symbol);
  if (!out.entry && older_symbol) {
    out.symbol = older_symbol;
    out.entry = ::dlsym(handle, older_symbol);
  }
  if (!out.entry) {
    // A plug-in of another interface version exports the entry point of that version
    // ("..._v3"): name the version rather than only the missing symbol.
    const std::string ours(symbol);
    const std::string stem = ours.substr(0, ours.rfind("_v") + 2);
    for (int version = 1; version <= 99; ++version) {
      const std::string other = stem + std::to_string(version);
      if (other != ours && ::dlsym(handle, other.c_str()))
        library_node.fail("plug-in library " + rec.library + " exports " + other +
                          ": it implements interface version " + std::to_string(version) +
                          ", this aiauv-sim " + ours.substr(stem.size()) +
                          " (rebuild it against this SDK)");
    }
    library_node.fail("plug-in library " + rec.library + " does not export " + symbol +
                      (older_symbol ? std::string(" or ") + older_symbol : std::string()) +
                      " (extern \"C\", " + header + ")");
  }
  return out;
}

void checkPluginBuild(const io::YamlNode& library_node, const char* name,
                      const PluginBuildInfo& built, const PluginBuildInfo& ours, const char* kind,
                      VelocityLawPluginRecord& rec) {
  if (built.interface_version != ours.interface_version)
    library_node.fail("plug-in '" + std::string(name) + "' (" + rec.library + ") implements " +
                      kind + " plug-in interface version " +
                      std::to_string(built.interface_version) + "; this aiauv-sim implements " +
                      std::to_string(ours.interface_version) + " (rebuild it against this SDK)");
  // What the interface's layout depends on; the compiler may differ (it is recorded).
  if (built.standard_library != ours.standard_library || built.cxx11_abi != ours.cxx11_abi ||
      built.eigen_version != ours.eigen_version ||
      built.eigen_max_align_bytes != ours.eigen_max_align_bytes)
    library_node.fail("plug-in '" + std::string(name) + "' (" + rec.library +
                      ") was built with " + buildText(built) + "; this aiauv-sim with " +
                      buildText(ours) + " (the interface is C++: rebuild it with the same)");
  rec.name = name;
  rec.interface_version = built.interface_version;
  rec.compiler = built.compiler ? built.compiler : "";
  rec.fnv1a64 = fnv1a64File(rec.library);
}

void checkPluginParameterList(const io::YamlNode& library_node, const VelocityLawPluginRecord& rec,
                              const PluginParameter* parameters, int num_parameters) {
  std::vector<std::string> seen;
  for (int i = 0; i < num_parameters; ++i) {
    const PluginParameter& p = parameters[i];
    const std::string which = "parameter " + std::to_string(i + 1) +
                              (p.name ? std::string(" '") + p.name + "'" : std::string());
    const auto bad = [&](const std::string& what) {
      library_node.fail("plug-in '" + rec.name + "' (" + rec.library + ") declares its " + which +
                        " " + what);
    };
    if (!p.name || !*p.name) bad("without a name");
    if (std::find(seen.begin(), seen.end(), p.name) != seen.end()) bad("twice");
    seen.emplace_back(p.name);
    if (p.size != PluginParameterSize::kScalar && p.size != PluginParameterSize::kPerComponent)
      bad("with an unknown size kind " + std::to_string(static_cast<int>(p.size)));
    if (!(p.min <= p.max)) bad("with an empty range [min, max]");
    if (!p.required && !(std::isfinite(p.default_value) && p.default_value >= p.min &&
                         p.default_value <= p.max))
      bad("with a default outside its range");
  }
}

PluginParameters readPluginParameters(const io::YamlNode& owner, const char* key,
                                      const PluginParameter* parameters, int num_parameters,
                                      int nv) {
  std::vector<std::string> names;
  for (int i = 0; i < num_parameters; ++i)
    names.push_back(parameters[i].name);
  const std::optional<io::YamlNode> given = owner.find(key);
  bool any_required = false;
  for (int i = 0; i < num_parameters; ++i)
    any_required = any_required || parameters[i].required;
  if (!given && any_required) owner.required(key);
  if (given) given->checkKeys(names);
  std::vector<std::pair<std::string, VecX>> values;
  for (int i = 0; i < num_parameters; ++i) {
    const PluginParameter& p = parameters[i];
    std::optional<io::YamlNode> node = given ? given->find(p.name) : std::nullopt;
    if (!node && p.required) given->required(p.name);
    values.emplace_back(p.name, readParameter(p, node, nv));
  }
  return PluginParameters(nv, std::move(values));
}

std::string fnv1a64File(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  Fnv1a64 h;
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    h.update(buffer, static_cast<std::size_t>(in.gcount()));
    if (in.eof()) break;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h.value()));
  return text;
}

}  // namespace aiauv::app
