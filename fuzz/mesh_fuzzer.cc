// ImportMesh on arbitrary bytes: a clean kg::InputError or a mesh, nothing
// else. The first byte picks the file's extension (.obj, .ply or .stl), the
// rest is its content.
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_input_file.h"
#include "models/mesh_import.h"
#include "runtime/common/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".obj", ".ply", ".stl"};
  const auto path = kg::fuzz::WriteInputFile(data + 1, size - 1, kExtensions[data[0] % 3]);
  try {
    kg::ImportMesh(path);
  } catch (const kg::InputError&) {
  }
  return 0;
}
