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

void CheckPlyHeader(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::ifstream in(path, std::ios::binary);
  std::string header(kMaxPlyHeaderBytes, '\0');
  in.read(header.data(), static_cast<std::streamsize>(header.size()));
  header.resize(static_cast<std::size_t>(in.gcount()));
  if (header.rfind("ply", 0) != 0) return;  // not PLY: the parser says so
  // "end_header" on a line of its own, followed by a line end.
  std::size_t end = header.find("\nend_header");
  while (end != std::string::npos) {
    const std::size_t after = end + 11;
    if (after < header.size() && (header[after] == '\n' || header.compare(after, 2, "\r\n") == 0))
      break;
    end = header.find("\nend_header", after);
  }
  if (end == std::string::npos) {
    throw InputError(name + ": no end_header line in the first " +
                     std::to_string(kMaxPlyHeaderBytes) +
                     " bytes of the PLY file (truncated, or not a PLY header)");
  }
  const std::size_t data_start = header.find('\n', end + 1) + 1;
  bool ascii = false;
  std::vector<PlyElement> elements;
  std::istringstream lines(header.substr(0, end));
  int line_no = 0;
  auto fail = [&](const std::string& what) {
    throw InputError(name + ": PLY header line " + std::to_string(line_no) + ": " + what);
  };
  for (std::string line; std::getline(lines, line);) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (line_no == 1 || keyword.empty() || keyword == "comment" || keyword == "obj_info") {
      continue;
    } else if (keyword == "format") {
      std::string format, version;
      words >> format >> version;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        fail("unknown format '" + format + "'");
      ascii = format == "ascii";
    } else if (keyword == "element") {
      PlyElement e;
      std::string count;
      words >> e.name >> count;
      if (e.name.empty() || count.empty() ||
          count.find_first_not_of("0123456789") != std::string::npos)
        fail("expected 'element NAME COUNT', got '" + line + "'");
      errno = 0;
      e.count = std::strtoumax(count.c_str(), nullptr, 10);
      if (errno == ERANGE) fail(count + " " + e.name + " elements, more than any file holds");
      elements.push_back(e);
    } else if (keyword == "property") {
      if (elements.empty()) fail("a property before any element");
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type;
        const std::uintmax_t count_bytes = PlyTypeBytes(count_type);
        if (count_bytes == 0 || count_type.find("float") != std::string::npos ||
            count_type == "double" || PlyTypeBytes(item_type) == 0)
          fail("expected 'property list COUNT_TYPE ITEM_TYPE NAME', got '" + line + "'");
        elements.back().min_bytes += ascii ? 2 : count_bytes;  // a list takes at least its count
      } else {
        const std::uintmax_t bytes = PlyTypeBytes(type);
        if (bytes == 0) fail("unknown property type '" + type + "'");
        elements.back().min_bytes += ascii ? 2 : bytes;
      }
    } else {
      fail("unknown keyword '" + keyword + "'");
    }
  }
  const std::uintmax_t available = std::filesystem::file_size(path) - data_start;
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
