#pragma once
// Content hashes for provenance: a bundle records the hash of what it was
// built from so `make demo` rebuilds only what changed.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace kg {

// 64-bit FNV-1a of `bytes`, continuing from `seed` (the FNV offset basis by default).
std::uint64_t Fnv1a64(std::string_view bytes, std::uint64_t seed = 0xcbf29ce484222325ULL);

// FNV-1a of a file's bytes as 16 lowercase hex digits. Throws kg::InputError
// naming the file when it cannot be read.
std::string HashFile(const std::filesystem::path& path);

// 16 lowercase hex digits of `value`.
std::string ToHex64(std::uint64_t value);

}  // namespace kg
