#pragma once
// Output files of the CLI commands are written to "<path>.tmp" and renamed
// into place, so a failure never leaves a half-written file.

#include <filesystem>
#include <string>

namespace kg::cli {

// Writes `text` to `path` atomically. Throws kg::InputError naming the file
// when it cannot be written or moved into place (the temporary is removed).
void WriteFileAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace kg::cli
