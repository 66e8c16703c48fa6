#pragma once
// LZF, the byte-oriented LZ77 format of liblzf that PCD binary_compressed
// data uses. A stream is a sequence of
//   literal runs:     one byte 000LLLLL, then L + 1 bytes (1..32) copied;
//   back-references:  LLLOOOOO [LLLLLLLL when LLL = 7] OOOOOOOO, copying
//                     length + 2 bytes (3..264) from `offset` + 1 bytes
//                     back (1..8192) in the output, overlaps allowed.
// Internal to runtime/cloud_io.

#include <cstddef>
#include <string>
#include <string_view>

namespace kg {

// A back-reference of 3 bytes yields at most 264: no stream of n bytes
// decompresses to more than n * kLzfMaxExpansion bytes.
inline constexpr size_t kLzfMaxExpansion = 88;

// Compresses `data` (at most data.size() + data.size() / 32 + 1 bytes out).
std::string LzfCompress(std::string_view data);

// Decompresses `compressed` into exactly `out_size` bytes at `out`. Returns
// false, with what is wrong in `error`, when the stream is malformed or does
// not decompress to exactly `out_size` bytes; it never reads or writes
// outside the two buffers.
bool LzfDecompress(std::string_view compressed, char* out, size_t out_size, std::string* error);

}  // namespace kg
