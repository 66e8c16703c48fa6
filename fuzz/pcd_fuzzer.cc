// DecodePcd on arbitrary bytes: a clean kg::InputError or a cloud, nothing else.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "runtime/cloud_io/pcd_format.h"
#include "runtime/common/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  kg::PcdViewpoint viewpoint;
  try {
    kg::DecodePcd(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.pcd",
                  &viewpoint);
  } catch (const kg::InputError&) {
  }
  return 0;
}
