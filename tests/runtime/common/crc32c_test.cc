#include "runtime/common/crc32c.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace kg {
namespace {

TEST(Crc32cTest, MatchesTheStandardCheckValue) {
  const std::string s = "123456789";
  EXPECT_EQ(Crc32c(s.data(), s.size()), 0xE3069283u);
  EXPECT_EQ(Crc32cPortable(s.data(), s.size()), 0xE3069283u);
  EXPECT_EQ(Crc32c(nullptr, 0), 0u);
}

TEST(Crc32cTest, InstructionAndTableAgreeAndContinue) {
  std::mt19937 rng(7);
  std::vector<unsigned char> buf(4099);
  for (auto& b : buf) b = static_cast<unsigned char>(rng());
  for (std::size_t n : {0, 1, 7, 8, 9, 63, 1000, 4099}) {
    EXPECT_EQ(Crc32c(buf.data(), n), Crc32cPortable(buf.data(), n)) << n;
    const std::size_t cut = n / 3;
    EXPECT_EQ(Crc32c(buf.data() + cut, n - cut, Crc32c(buf.data(), cut)), Crc32c(buf.data(), n))
        << n;
  }
}

TEST(Crc32cTest, EverySingleByteChangeChangesTheValue) {
  std::vector<unsigned char> buf(257, 0x5A);
  const std::uint32_t ref = Crc32c(buf.data(), buf.size());
  for (std::size_t i = 0; i < buf.size(); ++i) {
    for (unsigned delta : {1u, 0x80u, 0xFFu}) {
      buf[i] ^= static_cast<unsigned char>(delta);
      EXPECT_NE(Crc32c(buf.data(), buf.size()), ref) << i;
      buf[i] ^= static_cast<unsigned char>(delta);
    }
  }
}

}  // namespace
}  // namespace kg
