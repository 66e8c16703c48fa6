#pragma once
// A whole file read into memory, for readers that parse bytes.

#include <filesystem>
#include <string>

namespace kg {

// The bytes of `path`. Throws kg::InputError "<path>: cannot open <what>" or
// "<path>: cannot read <what>".
std::string ReadFileBytes(const std::filesystem::path& path, const std::string& what = "the file");

}  // namespace kg
