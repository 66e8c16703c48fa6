// ReadDemoCsv on arbitrary bytes: a clean kg::InputError or demonstrations.
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_input_file.h"
#include "learn/demos_io/demo_csv.h"
#include "runtime/common/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = kg::fuzz::WriteInputFile(data, size, ".csv");
  try {
    kg::ReadDemoCsv(path);
  } catch (const kg::InputError&) {
  }
  return 0;
}
