// Depth images in: 16-bit PNG round trip, back-projection with pinhole
// intrinsics, and clear errors for files that are not depth images.

#include "runtime/cloud_io/depth_image.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

#include "runtime/common/error.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

namespace fs = std::filesystem;

void WriteText(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

DepthImage Ramp(int width, int height) {
  DepthImage image;
  image.width = width;
  image.height = height;
  for (int i = 0; i < width * height; ++i)
    image.depth.push_back(static_cast<std::uint16_t>(i % 7 == 0 ? 0 : 500 + 37 * i));
  return image;
}

TEST(DepthImageTest, RoundTripsSixteenBitSamples) {
  const fs::path dir = testing::FreshTempDir("depth_image");
  const DepthImage image = Ramp(13, 5);  // samples above 255 and 4096: every bit counts
  WriteDepthPng(dir / "d.png", image);
  const DepthImage back = ReadDepthPng(dir / "d.png");
  EXPECT_EQ(back.width, 13);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.depth, image.depth);
}

TEST(DepthImageTest, BackProjectsWithThePinholeModel) {
  DepthIntrinsics k;
  k.fx = 500, k.fy = 400, k.cx = 2, k.cy = 1, k.width = 4, k.height = 3;
  DepthImage image;
  image.width = 4, image.height = 3;
  image.depth.assign(12, 0);
  image.depth[1 * 4 + 2] = 1000;  // at the principal point, 1 m
  image.depth[2 * 4 + 3] = 2000;  // one pixel right and down, 2 m
  const PointCloud c = DepthImageToCloud(image, k, "d.png");
  EXPECT_TRUE(c.organised());
  EXPECT_EQ(c.width, 4);
  EXPECT_EQ(c.height, 3);
  EXPECT_TRUE(c.points.col(1 * 4 + 2).isApprox(Eigen::Vector3f(0, 0, 1)));
  EXPECT_TRUE(c.points.col(2 * 4 + 3).isApprox(Eigen::Vector3f(2.0f / 500, 2.0f / 400, 2)));
  EXPECT_FALSE(c.valid(0));  // no return: NaN
  k.width = 5;
  EXPECT_NE(ErrorOf([&] { DepthImageToCloud(image, k, "d.png"); }).find("d.png: image of 4 x 3"),
            std::string::npos);
}

TEST(DepthImageTest, ReadsIntrinsicsAndNamesTheBadField) {
  const fs::path dir = testing::FreshTempDir("depth_intrinsics");
  WriteText(dir / "k.json",
            R"({"fx": 570.3, "fy": 570.3, "cx": 319.5, "cy": 239.5, "width": 640, "height": 480})");
  const DepthIntrinsics k = ReadDepthIntrinsics(dir / "k.json");
  EXPECT_EQ(k.width, 640);
  EXPECT_DOUBLE_EQ(k.cy, 239.5);
  EXPECT_DOUBLE_EQ(k.depth_scale, 0.001);  // millimetres by default
  const auto bad = [&](const std::string& text) {
    WriteText(dir / "bad.json", text);
    return ErrorOf([&] { ReadDepthIntrinsics(dir / "bad.json"); });
  };
  EXPECT_NE(bad(R"({"fx": 1, "fy": 1, "cx": 1, "width": 2, "height": 2})").find("cy: missing"),
            std::string::npos);
  EXPECT_NE(bad(R"({"fx": 1, "fy": 1, "cx": 1, "cy": 1, "width": 2, "height": 2, "f": 3})")
                .find("f: unknown field"),
            std::string::npos);
  EXPECT_NE(bad(R"({"fx": -1, "fy": 1, "cx": 1, "cy": 1, "width": 2, "height": 2})").find("fx:"),
            std::string::npos);
  EXPECT_NE(bad(R"({"fx": 1, "fy": 1, "cx": 1, "cy": 1, "width": 2.5, "height": 2})")
                .find("whole numbers"),
            std::string::npos);
  EXPECT_NE(bad("{fx").find("bad.json: not valid JSON"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { ReadDepthIntrinsics(dir / "missing.json"); }).find("missing.json"),
            std::string::npos);
}

TEST(DepthImageTest, RejectsFilesThatAreNotDepthImages) {
  const fs::path dir = testing::FreshTempDir("depth_bad");
  WriteText(dir / "text.png", "not a png at all");
  EXPECT_NE(ErrorOf([&] { ReadDepthPng(dir / "text.png"); }).find("text.png: not a PNG"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { ReadDepthPng(dir / "missing.png"); }).find("missing.png"),
            std::string::npos);
  // A valid PNG cut short.
  WriteDepthPng(dir / "d.png", Ramp(64, 64));
  std::ifstream in(dir / "d.png", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(dir / "cut.png", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  EXPECT_NE(ErrorOf([&] { ReadDepthPng(dir / "cut.png"); }).find("cut.png: corrupt PNG"),
            std::string::npos);
  EXPECT_THROW(WriteDepthPng(dir / "x.png", DepthImage{2, 2, {1, 2, 3}}), ArgumentError);
}

// The PNG CRC-32 (polynomial 0xEDB88320) of bytes [begin, end).
std::uint32_t PngCrc(const std::string& bytes, std::size_t begin, std::size_t end) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = begin; i < end; ++i) {
    c ^= static_cast<unsigned char>(bytes[i]);
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c ^ 0xFFFFFFFFu;
}

void PutBigEndian(std::string* bytes, std::size_t at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) (*bytes)[at + k] = static_cast<char>(v >> (24 - 8 * k));
}

// A small PNG whose header claims 50000 x 50000 pixels (5 GB of samples) is
// refused before anything is allocated for it.
TEST(DepthImageTest, RefusesAHeaderClaimingAHugeImage) {
  const fs::path dir = testing::FreshTempDir("depth_huge");
  WriteDepthPng(dir / "d.png", Ramp(8, 8));
  std::ifstream in(dir / "d.png", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  ASSERT_EQ(bytes.substr(12, 4), "IHDR");
  PutBigEndian(&bytes, 16, 50000);  // width
  PutBigEndian(&bytes, 20, 50000);  // height
  PutBigEndian(&bytes, 29, PngCrc(bytes, 12, 29));
  std::ofstream(dir / "huge.png", std::ios::binary) << bytes;
  const std::string e = ErrorOf([&] { ReadDepthPng(dir / "huge.png"); });
  EXPECT_NE(e.find("huge.png"), std::string::npos) << e;
  EXPECT_NE(e.find("50000 x 50000 pixels is larger than any depth sensor's"), std::string::npos)
      << e;
}

}  // namespace
}  // namespace kg
