// ReadDepthPng on arbitrary bytes: a clean kg::InputError or a depth image,
// nothing else.
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_input_file.h"
#include "runtime/cloud_io/depth_image.h"
#include "runtime/common/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = kg::fuzz::WriteInputFile(data, size, ".png");
  try {
    kg::ReadDepthPng(path);
  } catch (const kg::InputError&) {
  }
  return 0;
}
