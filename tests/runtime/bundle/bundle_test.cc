#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/bundle/mesh_section.h"
#include "runtime/common/error.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

namespace fs = std::filesystem;

TriangleMesh Tetrahedron(double s) {
  TriangleMesh m;
  m.vertices.resize(3, 4);
  m.vertices << 0, s, 0, 0,  //
      0, 0, s, 0,            //
      0, 0, 0, s;
  m.faces.resize(3, 4);
  m.faces << 0, 0, 0, 1,  //
      2, 1, 3, 2,         //
      1, 3, 2, 3;
  return m;
}

BundleMeta Meta() {
  BundleMeta meta;
  meta.name = "tetra";
  meta.symmetry = Symmetry::kContinuousZ;
  meta.seed = 42;
  meta.source_hash = "0123456789abcdef";
  meta.build_params = R"({"samples":100})";
  return meta;
}

void ExpectThrowsWith(const std::function<void()>& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "expected an InputError mentioning '" << needle << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

class BundleTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::FreshTempDir("bundle"); }
  fs::path Write(const BundleMeta& meta, const std::function<void(BundleWriter&)>& fill) {
    const fs::path path = dir_ / (meta.name + ".h5");
    BundleWriter w(path, meta);
    fill(w);
    w.Commit();
    return path;
  }
  fs::path dir_;
};

TEST_F(BundleTest, RoundTripsBitExact) {
  CollisionGeometry g;
  g.mesh = Tetrahedron(0.1);
  g.mesh.vertices(0, 1) = 0.1 + 1e-17;  // not representable in float: must survive as double
  g.convex_pieces = {Tetrahedron(0.05), Tetrahedron(0.07)};
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic> bytes(2, 3);
  bytes << 1, 2, 3, 250, 251, 252;
  const fs::path path = Write(Meta(), [&](BundleWriter& w) {
    h5::Group c = w.CreateSection(kCollisionSection);
    WriteCollisionGeometry(c, g);
    h5::Group extra = w.CreateSection("extra");
    extra.WriteMatrix<std::uint8_t>("bytes", bytes);
    extra.WriteVector<float>("floats", {1.5f, -2.25f});
    extra.SetAttr("pi", 3.141592653589793);
  });
  const BundleReader r(path);
  EXPECT_EQ(r.meta().name, "tetra");
  EXPECT_EQ(r.meta().symmetry, Symmetry::kContinuousZ);
  EXPECT_EQ(r.meta().seed, 42);
  EXPECT_EQ(r.meta().source_hash, "0123456789abcdef");
  EXPECT_EQ(r.meta().build_params, R"({"samples":100})");
  EXPECT_EQ(r.meta().schema_version, kBundleSchemaVersion);
  EXPECT_FALSE(r.meta().created_utc.empty());
  EXPECT_EQ(r.Sections(), (std::vector<std::string>{kCollisionSection, "extra"}));
  const CollisionGeometry back = ReadCollisionGeometry(r.Section(kCollisionSection));
  EXPECT_TRUE((back.mesh.vertices.array() == g.mesh.vertices.array()).all());
  EXPECT_EQ(back.mesh.faces, g.mesh.faces);
  ASSERT_EQ(back.convex_pieces.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(
        (back.convex_pieces[i].vertices.array() == g.convex_pieces[i].vertices.array()).all());
    EXPECT_EQ(back.convex_pieces[i].faces, g.convex_pieces[i].faces);
  }
  const h5::Group extra = r.Section("extra");
  EXPECT_EQ(extra.ReadMatrix<std::uint8_t>("bytes"), bytes);
  EXPECT_EQ(extra.ReadVector<float>("floats"), (std::vector<float>{1.5f, -2.25f}));
  EXPECT_EQ(extra.GetDouble("pi"), 3.141592653589793);
}

TEST_F(BundleTest, LargeArraysRoundTripThroughCompression) {
  Eigen::MatrixXd big = Eigen::MatrixXd::Random(20000, 3);
  const fs::path path = Write(Meta(), [&](BundleWriter& w) {
    w.CreateSection(kPpfSection).WriteMatrix<double>("big", big);
  });
  EXPECT_TRUE(
      (BundleReader(path).Section(kPpfSection).ReadMatrix<double>("big", 20000, 3).array() ==
       big.array())
          .all());
}

// Streaming reads see every row once, in order, in blocks of whole chunks,
// with the values ReadMatrix / ReadVector return; and check as they do.

TEST_F(BundleTest, RejectsTruncatedFile) {
  const fs::path path = Write(Meta(), [&](BundleWriter& w) {
    w.CreateSection(kPpfSection).WriteMatrix<double>("big", Eigen::MatrixXd::Random(20000, 3));
  });
  const auto size = fs::file_size(path);
  fs::resize_file(path, size / 2);
  ExpectThrowsWith(
      [&] {
        BundleReader r(path);
        ReadCollisionGeometry(r.Section(kPpfSection));
      },
      path.string());
  fs::resize_file(path, 100);
  ExpectThrowsWith([&] { BundleReader r(path); }, path.string());
}

TEST_F(BundleTest, RejectsWrongSchemaVersion) {
  BundleMeta meta = Meta();
  meta.schema_version = 7;
  const fs::path path = Write(meta, [](BundleWriter&) {});
  ExpectThrowsWith([&] { BundleReader r(path); }, "unsupported bundle schema version 7");
}

TEST_F(BundleTest, RejectsNanInDataset) {
  CollisionGeometry g;
  g.mesh = Tetrahedron(0.1);
  g.mesh.vertices(2, 3) = std::numeric_limits<double>::quiet_NaN();
  const fs::path path = Write(Meta(), [&](BundleWriter& w) {
    h5::Group c = w.CreateSection(kCollisionSection);
    WriteCollisionGeometry(c, g);
  });
  const BundleReader r(path);
  ExpectThrowsWith([&] { ReadCollisionGeometry(r.Section(kCollisionSection)); },
                   "/collision/mesh_vertices: non-finite");
}

TEST_F(BundleTest, RejectsWrongShapesAndMissingParts) {
  const fs::path path = Write(Meta(), [&](BundleWriter& w) {
    h5::Group c = w.CreateSection(kCollisionSection);
    c.WriteMatrix<double>("mesh_vertices", Eigen::MatrixXd::Zero(4, 2));
  });
  const BundleReader r(path);
  ExpectThrowsWith([&] { ReadCollisionGeometry(r.Section(kCollisionSection)); },
                   "expected shape (* x 3), got (4 x 2)");
  ExpectThrowsWith([&] { r.Section(kGraspSection); }, "no 'grasps' section");
  ExpectThrowsWith([&] { BundleReader missing(dir_ / "missing.h5"); }, "missing.h5");
  const fs::path junk = dir_ / "junk.h5";
  std::ofstream(junk) << "not hdf5";
  ExpectThrowsWith([&] { BundleReader bad(junk); }, "not a sealed kgrasp bundle");
}

TEST_F(BundleTest, AbandonedWriteLeavesNoFile) {
  const fs::path path = dir_ / "tetra.h5";
  try {
    BundleWriter w(path, Meta());
    w.CreateSection(kPpfSection).WriteVector<double>("x", {1, 2, 3});
    throw std::runtime_error("build failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::is_empty(dir_)) << "temporary file left behind";
  // An existing bundle survives a failed rebuild untouched.
  const fs::path good = Write(Meta(), [](BundleWriter&) {});
  const auto before = fs::last_write_time(good);
  try {
    BundleWriter w(good, Meta());
    throw std::runtime_error("build failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(fs::last_write_time(good), before);
  EXPECT_NO_THROW(BundleReader{good});
  EXPECT_THROW(BundleWriter(dir_ / "no_such_dir" / "x.h5", Meta()), InputError);
}

}  // namespace
}  // namespace kg
