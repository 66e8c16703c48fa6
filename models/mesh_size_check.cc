#include "models/mesh_size_check.h"

#include <cerrno>
#include <cinttypes>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/common/error.h"

namespace kg {
namespace {

constexpr std::size_t kMaxPlyHeaderBytes = 64 * 1024;

// Bytes of a binary PLY scalar type, 0 when the name is not one.
std::uintmax_t PlyTypeBytes(const std::string& type) {
  static const std::map<std::string, std::uintmax_t> kBytes = {
      {"char", 1},   {"int8", 1},    {"uchar", 1},  {"uint8", 1},  {"short", 2}, {"int16", 2},
      {"ushort", 2}, {"uint16", 2},  {"int", 4},    {"int32", 4},  {"uint", 4},  {"uint32", 4},
      {"float", 4},  {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = kBytes.find(type);
  return it == kBytes.end() ? 0 : it->second;
}

struct PlyElement {
  std::string name;
  std::uintmax_t count = 0;
  std::uintmax_t min_bytes = 0;  // the fewest bytes one element can take
};

}  // namespace

void CheckBinaryStlSize(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char head[84] = {};
  in.read(head, sizeof(head));
  const std::streamsize got = in.gcount();
  if (got >= 5 && std::string(head, 5) == "solid") return;
  const std::uintmax_t size = std::filesystem::file_size(path);
  if (got < 84) {
    throw InputError(path.string() + ": binary STL is " + std::to_string(size) +
                     " bytes, shorter than its 84-byte header");
  }
  std::uint32_t n = 0;
  std::memcpy(&n, head + 80, 4);
  const std::uintmax_t expected = 84 + 50 * static_cast<std::uintmax_t>(n);
  if (size < expected) {
    throw InputError(path.string() + ": binary STL is truncated: its header promises " +
                     std::to_string(n) + " triangles (" + std::to_string(expected) +
                     " bytes), the file has " + std::to_string(size) + " bytes");
  }
}

void CheckPlyDeclaredSize(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::ifstream in(path, std::ios::binary);
  std::string header(kMaxPlyHeaderBytes, '\0');
  in.read(header.data(), static_cast<std::streamsize>(header.size()));
  header.resize(static_cast<std::size_t>(in.gcount()));
  if (header.rfind("ply", 0) != 0) return;  // not PLY: the parser says so
  const std::size_t end = header.find("end_header");
  if (end == std::string::npos) {
    throw InputError(name + ": no end_header in the first " + std::to_string(kMaxPlyHeaderBytes) +
                     " bytes of the PLY file (truncated, or not a PLY header)");
  }
  const std::size_t data_start = header.find('\n', end);
  if (data_start == std::string::npos) return;
  bool ascii = false;
  std::vector<PlyElement> elements;
  std::istringstream lines(header.substr(0, end));
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      std::string format;
      words >> format;
      ascii = format == "ascii";
    } else if (keyword == "element") {
      PlyElement e;
      std::string count;
      words >> e.name >> count;
      if (count.empty() || count.find_first_not_of("0123456789") != std::string::npos) return;
      errno = 0;
      e.count = std::strtoumax(count.c_str(), nullptr, 10);
      if (errno == ERANGE) {
        throw InputError(name + ": the PLY header declares " + count + " " + e.name +
                         " elements, more than any file holds");
      }
      elements.push_back(e);
    } else if (keyword == "property" && !elements.empty()) {
      std::string type;
      words >> type;
      if (type == "list") words >> type;  // the count's type: a list takes at least that
      const std::uintmax_t bytes = PlyTypeBytes(type);
      if (bytes == 0) return;
      elements.back().min_bytes += ascii ? 2 : bytes;
    }
  }
  const std::uintmax_t available = std::filesystem::file_size(path) - (data_start + 1);
  std::uintmax_t needed = 0;
  for (const PlyElement& e : elements) {
    std::uintmax_t bytes = 0;
    if (__builtin_mul_overflow(e.count, e.min_bytes, &bytes) ||
        __builtin_add_overflow(needed, bytes, &needed) || needed > available) {
      throw InputError(name + ": the PLY header declares " + std::to_string(e.count) + " " +
                       e.name + " elements, which need more than the " + std::to_string(available) +
                       " bytes that follow the header (truncated, or a wrong count)");
    }
  }
}

}  // namespace kg
