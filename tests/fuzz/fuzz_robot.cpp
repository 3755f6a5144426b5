// The robot loader on arbitrary text: every outcome must be a model or an InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "aiauv/io/input_error.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    aiauv::parseRobotModel(text, "fuzz_robot.yaml");
  } catch (const aiauv::InputError&) {
  }
  return 0;
}
