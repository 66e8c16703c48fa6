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
    CheckPlyHeader(p);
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

// Found by mesh_fuzzer: Assimp aborts the process on an unknown property
// type ("floWt"); the header check refuses it first.
TEST(MeshSizeCheck, AnUnknownPropertyTypeIsRefusedBeforeAssimpSeesIt) {
  std::string ply = AsciiPly("3", "1");
  ply.replace(ply.find("property float z"), 16, "property floWt z");
  const fs::path p = Write("type.ply", ply);
  EXPECT_NE(Message(p).find("PLY header line 6: unknown property type 'floWt'"), std::string::npos)
      << Message(p);
  EXPECT_THROW(ImportMesh(p, {}), InputError);
}

TEST(MeshSizeCheck, MalformedHeaderLinesAreRefused) {
  const std::string ok = AsciiPly("3", "1");
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = ok;
    s.replace(s.find(from), from.size(), to);
    return Message(Write("bad.ply", s));
  };
  EXPECT_NE(with("format ascii", "format gzip").find("unknown format 'gzip'"), std::string::npos);
  EXPECT_NE(with("element vertex 3", "element vertex three").find("expected 'element NAME COUNT'"),
            std::string::npos);
  EXPECT_NE(with("list uchar int", "list float int").find("expected 'property list"),
            std::string::npos);
  EXPECT_NE(with("element face", "elephant face").find("unknown keyword 'elephant'"),
            std::string::npos);
  EXPECT_EQ(with("format ascii 1.0", "format ascii 1.0\ncomment made by hand"), "");
}

TEST(MeshSizeCheck, AHeaderWithoutEndIsRefused) {
  const std::string m =
      Message(Write("open.ply", "ply\nformat ascii 1.0\n" + std::string(70000, 'c')));
  EXPECT_NE(m.find("no end_header"), std::string::npos) << m;
}

// Found by mesh_fuzzer: "end_header" inside another word, with no line end
// after it, made Assimp's PLY parser loop for ever. It must stand on a line
// of its own.
TEST(MeshSizeCheck, EndHeaderMustBeALineOfItsOwn) {
  for (const std::string& text :
       {std::string("ply\nformat ascii 1.0\neend_headerle\x01ply]formatme ant vsci"),
        std::string("ply\nformat ascii 1.0\nend_header")}) {
    const std::string m = Message(Write("end.ply", text));
    EXPECT_NE(m.find("no end_header line"), std::string::npos) << m;
  }
  EXPECT_EQ(Message(Write("crlf.ply", "ply\r\nformat ascii 1.0\r\nend_header\r\n")), "");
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
