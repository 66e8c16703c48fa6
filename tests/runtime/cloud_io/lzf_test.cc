#include "runtime/cloud_io/lzf.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace kg {
namespace {

// KG_FUZZ_SEED overrides the fixed seed of the random tests.
unsigned Seed() {
  const char* text = std::getenv("KG_FUZZ_SEED");
  return text != nullptr ? static_cast<unsigned>(std::strtoul(text, nullptr, 10)) : 20240611u;
}

std::string Decompress(const std::string& compressed, size_t size, bool* ok, std::string* error) {
  std::string out(size, '\0');
  *ok = LzfDecompress(compressed, out.data(), out.size(), error);
  return out;
}

void ExpectRoundTrip(const std::string& data) {
  const std::string packed = LzfCompress(data);
  EXPECT_LE(packed.size(), data.size() + data.size() / 32 + 1);
  bool ok = false;
  std::string error;
  EXPECT_EQ(Decompress(packed, data.size(), &ok, &error), data);
  EXPECT_TRUE(ok) << error;
}

TEST(LzfTest, RoundTripsDataOfEveryShape) {
  std::mt19937 rng(Seed());
  std::uniform_int_distribution<int> byte(0, 255);
  ExpectRoundTrip("");
  ExpectRoundTrip("a");
  ExpectRoundTrip("ab");
  ExpectRoundTrip("abcabcabcabcabcabcabcabc");
  ExpectRoundTrip(std::string(100000, 'x'));  // runs longer than one back-reference
  std::string random(70000, '\0');
  for (char& c : random) c = static_cast<char>(byte(rng));
  ExpectRoundTrip(random);  // incompressible: literal runs only
  // Repeats just inside and just beyond the 8192-byte reach of a reference.
  for (size_t gap : {8190u, 8191u, 8192u, 8193u, 9000u}) {
    std::string block(gap, '\0');
    for (char& c : block) c = static_cast<char>(byte(rng));
    ExpectRoundTrip(block + block.substr(0, 500) + block);
  }
  // Float columns as a PCD file holds them: smooth, with repeated NaN rows.
  std::string columns;
  for (int i = 0; i < 20000; ++i) {
    const float v =
        i % 7 == 0 ? std::numeric_limits<float>::quiet_NaN() : 0.001f * static_cast<float>(i / 3);
    columns.append(reinterpret_cast<const char*>(&v), sizeof(v));
  }
  ExpectRoundTrip(columns);
  EXPECT_LT(LzfCompress(columns).size(), columns.size() * 2 / 3);
  EXPECT_LT(LzfCompress(std::string(100000, 'x')).size(), 1500u);
}

TEST(LzfTest, RejectsMalformedStreams) {
  const auto error_of = [](const std::string& compressed, size_t size) {
    bool ok = true;
    std::string error;
    Decompress(compressed, size, &ok, &error);
    EXPECT_FALSE(ok);
    return error;
  };
  // A literal run of 4 bytes with only 2 present.
  EXPECT_NE(error_of(std::string("\x03"
                                 "ab",
                                 3),
                     4)
                .find("literal run past the end"),
            std::string::npos);
  // A back-reference as the very first item.
  EXPECT_NE(error_of(std::string("\x20\x00", 2), 3).find("before the start"), std::string::npos);
  // A back-reference missing its offset byte, and a long one missing its length byte.
  EXPECT_NE(error_of(std::string("\x00"
                                 "a"
                                 "\x20",
                                 3),
                     4)
                .find("cut short"),
            std::string::npos);
  EXPECT_NE(error_of(std::string("\x00"
                                 "a"
                                 "\xe0",
                                 3),
                     12)
                .find("cut short"),
            std::string::npos);
  // More output than expected, and less.
  const std::string packed = LzfCompress("hello hello hello hello");
  EXPECT_NE(error_of(packed, 10).find("more output"), std::string::npos);
  EXPECT_NE(error_of(packed, 40).find("decompresses to 23 bytes, expected 40"), std::string::npos);
}

// Random corruptions of a valid stream decompress or fail cleanly, never
// touching memory outside the buffers (run under ASan to see it).
TEST(LzfTest, CorruptStreamsFailCleanly) {
  std::mt19937 rng(Seed());
  std::string data;
  for (int i = 0; i < 3000; ++i) data += "point " + std::to_string(i % 97) + " ";
  const std::string packed = LzfCompress(data);
  std::uniform_int_distribution<size_t> where(0, packed.size() - 1);
  std::uniform_int_distribution<int> byte(0, 255);
  int failed = 0;
  for (int trial = 0; trial < 500; ++trial) {
    std::string bad = packed;
    for (int k = 0; k < 1 + trial % 4; ++k) bad[where(rng)] = static_cast<char>(byte(rng));
    if (trial % 5 == 0) bad.resize(where(rng));
    bool ok = false;
    std::string error;
    const std::string out = Decompress(bad, data.size(), &ok, &error);
    failed += ok ? 0 : 1;
    EXPECT_EQ(ok, error.empty()) << error;
  }
  EXPECT_GT(failed, 100);
}

}  // namespace
}  // namespace kg
