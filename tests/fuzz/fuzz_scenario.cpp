// The scenario loader with referenced files: the input is up to three files separated by a line
// "#%%": the scenario (s.yaml), a robot file (r.yaml) and a controller file (c.yaml), written
// next to each other so that the scenario can reference them ("robot: r.yaml"). Every outcome
// must be a scenario or an InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "aiauv/io/input_error.hpp"
#include "aiauv/app/scenario_loader.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const char* names[] = {"s.yaml", "r.yaml", "c.yaml"};
  std::size_t start = 0;
  std::string scenario;
  for (int i = 0; i < 3; ++i) {
    const std::size_t sep = i < 2 ? input.find("\n#%%\n", start) : std::string::npos;
    const std::string part =
        input.substr(start, sep == std::string::npos ? std::string::npos : sep - start);
    const std::string path = aiauv::fuzz::writeScratch(names[i], part);
    if (i == 0) scenario = path;
    if (sep == std::string::npos) {
      for (int j = i + 1; j < 3; ++j)
        aiauv::fuzz::writeScratch(names[j], "");
      break;
    }
    start = sep + 5;
  }
  try {
    aiauv::loadScenario(scenario);
  } catch (const aiauv::InputError&) {
  }
  return 0;
}
