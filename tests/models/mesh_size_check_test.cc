#include "models/mesh_size_check.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "models/mesh_import.h"
#include "runtime/common/error.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

namespace fs = std::filesystem;

fs::path Write(const std::string& file, const std::string& bytes) {
  const fs::path p = testing::FreshTempDir("mesh_size") / file;
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

std::string Message(const fs::path& p) {
  try {
    CheckPlyDeclaredSize(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string AsciiPly(const std::string& vertices, const std::string& faces) {
  return "ply\nformat ascii 1.0\nelement vertex " + vertices +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " + faces +
         "\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
}

TEST(MeshSizeCheck, AnHonestPlyPasses) {
  EXPECT_EQ(Message(Write("ok.ply", AsciiPly("3", "1"))), "");
}

TEST(MeshSizeCheck, ABillionFacesInATinyPlyAreRefusedBeforeParsing) {
  const fs::path p = Write("huge.ply", AsciiPly("3", "1000000000"));
  const std::string m = Message(p);
  EXPECT_NE(m.find(p.string()), std::string::npos) << m;
  EXPECT_NE(m.find("declares 1000000000 face elements"), std::string::npos) << m;
  // ImportMesh runs the check first: the same refusal, no allocation for 10^9 faces.
  EXPECT_THROW(ImportMesh(p, {}), InputError);
}

TEST(MeshSizeCheck, ACountBeyondSixtyFourBitsIsRefused) {
  EXPECT_NE(Message(Write("ovf.ply", AsciiPly("99999999999999999999999", "1"))).find("more than"),
            std::string::npos);
}

TEST(MeshSizeCheck, ABinaryCountTimesItsSizeIsChecked) {
  std::string body =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\n"
      "property float x\nproperty float y\nproperty float z\nend_header\n";
  body += std::string(3 * 12, '\0');  // 3 of the 4 vertices
  EXPECT_NE(Message(Write("short.ply", body)).find("declares 4 vertex elements"),
            std::string::npos);
  body += std::string(12, '\0');
  EXPECT_EQ(Message(Write("full.ply", body)), "");
}

TEST(MeshSizeCheck, AHeaderWithoutEndIsRefused) {
  const std::string m =
      Message(Write("open.ply", "ply\nformat ascii 1.0\n" + std::string(70000, 'c')));
  EXPECT_NE(m.find("no end_header"), std::string::npos) << m;
}

TEST(MeshSizeCheck, ATruncatedBinaryStlIsRefused) {
  std::string stl(80, ' ');
  const std::uint32_t n = 1000000000;
  stl.append(reinterpret_cast<const char*>(&n), 4);
  stl += std::string(50, '\0');
  const fs::path p = Write("cut.stl", stl);
  try {
    CheckBinaryStlSize(p);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("promises 1000000000 triangles"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace kg
