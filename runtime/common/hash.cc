#include "runtime/common/hash.h"

#include <cstdio>

#include "runtime/common/file_bytes.h"

namespace kg {

std::uint64_t Fnv1a64(std::string_view bytes, std::uint64_t seed) {
  std::uint64_t h = seed;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string HashFile(const std::filesystem::path& path) {
  return ToHex64(Fnv1a64(ReadFileBytes(path, "file for hashing")));
}

std::string ToHex64(std::uint64_t value) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(value));
  return buf;
}

}  // namespace kg
