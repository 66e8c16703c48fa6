#pragma once
// For parsers that read files: the fuzz input written to a file in /dev/shm
// (memory, no disk), one per fuzzer process, rewritten for every input.

#include <cstddef>
#include <cstdint>
#include <filesystem>

namespace kg::fuzz {

// Writes `data` to the process's input file with `extension` (".csv") and returns its path.
std::filesystem::path WriteInputFile(const std::uint8_t* data, std::size_t size,
                                     const char* extension);

}  // namespace kg::fuzz
