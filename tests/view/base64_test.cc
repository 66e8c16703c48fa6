#include "view/base64.h"

#include <gtest/gtest.h>

#include <string>

namespace kg::view {
namespace {

// The test vectors of RFC 4648, section 10.
TEST(Base64Test, EncodesTheRfcVectors) {
  const std::pair<std::string, std::string> cases[] = {{"", ""},
                                                       {"f", "Zg=="},
                                                       {"fo", "Zm8="},
                                                       {"foo", "Zm9v"},
                                                       {"foob", "Zm9vYg=="},
                                                       {"fooba", "Zm9vYmE="},
                                                       {"foobar", "Zm9vYmFy"}};
  for (const auto& [in, out] : cases) EXPECT_EQ(Base64(in.data(), in.size()), out) << in;
}

TEST(Base64Test, EncodesEveryByteValue) {
  const unsigned char bytes[] = {0x00, 0xff, 0xfe, 0x80, 0x7f};
  EXPECT_EQ(Base64(bytes, sizeof(bytes)), "AP/+gH8=");
  const float one = 1.0f;  // 0x3f800000, little-endian
  EXPECT_EQ(Base64(&one, sizeof(one)), "AACAPw==");
}

}  // namespace
}  // namespace kg::view
