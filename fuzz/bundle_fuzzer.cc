// LoadObjectModel on arbitrary bytes: the seal refuses every file the bundle
// writer did not write, so nothing but a clean kg::InputError may come out;
// the corpus's sealed bundles take the fuzzer through the seal check.
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_input_file.h"
#include "runtime/common/error.h"
#include "runtime/pipeline/object_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = kg::fuzz::WriteInputFile(data, size, ".h5");
  try {
    kg::LoadObjectModel(path);
  } catch (const kg::InputError&) {
  }
  return 0;
}
