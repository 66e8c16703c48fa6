// DecodePly on arbitrary bytes: a clean kg::InputError or a cloud, nothing else.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "runtime/cloud_io/ply_format.h"
#include "runtime/common/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    kg::DecodePly(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.ply");
  } catch (const kg::InputError&) {
  }
  return 0;
}
