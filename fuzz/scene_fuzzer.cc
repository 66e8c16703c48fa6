// ParseScene on arbitrary bytes: a clean kg::InputError or a scene.
#include <cstddef>
#include <cstdint>
#include <string>

#include "runtime/common/error.h"
#include "sim/scene/scene_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    kg::ParseScene(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
  } catch (const kg::InputError&) {
  }
  return 0;
}
