#include "runtime/cloud_io/lzf.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

namespace kg {
namespace {

constexpr size_t kMaxLiteral = 32;     // bytes in one literal run
constexpr size_t kMaxDistance = 8192;  // how far back a reference reaches
constexpr size_t kMinMatch = 3;        // shorter matches are not worth a reference
constexpr size_t kMaxMatch = 264;      // 7 + 255 + 2
constexpr int kHashBits = 14;

uint32_t Hash(const uint8_t* p) {
  const uint32_t v = (uint32_t{p[0]} << 16) | (uint32_t{p[1]} << 8) | p[2];
  return (v * 2654435761u) >> (32 - kHashBits);
}

}  // namespace

std::string LzfCompress(std::string_view data) {
  const auto* in = reinterpret_cast<const uint8_t*>(data.data());
  const size_t n = data.size();
  std::string out;
  out.reserve(n + n / kMaxLiteral + 1);
  // Latest position + 1 of each hashed 3-byte prefix (0: none yet).
  std::vector<size_t> latest(size_t{1} << kHashBits, 0);
  size_t literal_start = 0;
  const auto flush_literals = [&](size_t end) {
    while (literal_start < end) {
      const size_t len = std::min(kMaxLiteral, end - literal_start);
      out.push_back(static_cast<char>(len - 1));
      out.append(data.data() + literal_start, len);
      literal_start += len;
    }
  };
  size_t i = 0;
  while (i + kMinMatch <= n) {
    const uint32_t h = Hash(in + i);
    const size_t candidate = latest[h];
    latest[h] = i + 1;
    if (candidate != 0 && i - (candidate - 1) <= kMaxDistance &&
        std::memcmp(in + candidate - 1, in + i, kMinMatch) == 0) {
      const size_t ref = candidate - 1;
      const size_t max_len = std::min(kMaxMatch, n - i);
      size_t len = kMinMatch;
      while (len < max_len && in[ref + len] == in[i + len]) ++len;
      flush_literals(i);
      const size_t offset = i - ref - 1;
      const size_t code = len - 2;
      if (code < 7) {
        out.push_back(static_cast<char>((code << 5) | (offset >> 8)));
      } else {
        out.push_back(static_cast<char>((7 << 5) | (offset >> 8)));
        out.push_back(static_cast<char>(code - 7));
      }
      out.push_back(static_cast<char>(offset & 0xff));
      // Index the positions inside the match so later data can refer to them.
      for (size_t j = i + 1; j < i + len && j + kMinMatch <= n; ++j) latest[Hash(in + j)] = j + 1;
      i += len;
      literal_start = i;
    } else {
      ++i;
    }
  }
  flush_literals(n);
  return out;
}

bool LzfDecompress(std::string_view compressed, char* out, size_t out_size, std::string* error) {
  const auto* ip = reinterpret_cast<const uint8_t*>(compressed.data());
  const uint8_t* const in_end = ip + compressed.size();
  auto* op = reinterpret_cast<uint8_t*>(out);
  uint8_t* const out_begin = op;
  uint8_t* const out_end = op + out_size;
  const auto fail = [&](const std::string& what) {
    *error = what + " at compressed byte " +
             std::to_string(ip - reinterpret_cast<const uint8_t*>(compressed.data()));
    return false;
  };
  while (ip < in_end) {
    const size_t ctrl = *ip++;
    if (ctrl < kMaxLiteral) {
      const size_t len = ctrl + 1;
      if (static_cast<size_t>(in_end - ip) < len)
        return fail("a literal run past the end of the data");
      if (static_cast<size_t>(out_end - op) < len)
        return fail("more output than the expected size");
      std::memcpy(op, ip, len);
      op += len;
      ip += len;
      continue;
    }
    size_t len = ctrl >> 5;
    if (len == 7) {
      if (ip == in_end) return fail("a back-reference cut short");
      len += *ip++;
    }
    len += 2;
    if (ip == in_end) return fail("a back-reference cut short");
    const size_t distance = ((ctrl & 0x1f) << 8) + *ip++ + 1;
    if (distance > static_cast<size_t>(op - out_begin)) {
      return fail("a back-reference before the start of the output");
    }
    if (static_cast<size_t>(out_end - op) < len) return fail("more output than the expected size");
    const uint8_t* ref = op - distance;
    if (distance >= len) {
      std::memcpy(op, ref, len);
      op += len;
    } else {
      // Overlapping: the reference repeats bytes this copy is writing.
      for (size_t k = 0; k < len; ++k) *op++ = *ref++;
    }
  }
  if (op != out_end) {
    *error = "the data decompresses to " + std::to_string(op - out_begin) + " bytes, expected " +
             std::to_string(out_size);
    return false;
  }
  return true;
}

}  // namespace kg
