#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "runtime/bundle/bundle_reader.h"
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
    h5::Group c = w.CreateSection("collision");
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
  EXPECT_EQ(r.Sections(), (std::vector<std::string>{"collision", "extra"}));
  const CollisionGeometry back = ReadCollisionGeometry(r.Section("collision"));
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
  const fs::path path = Write(
      Meta(), [&](BundleWriter& w) { w.CreateSection("ppf").WriteMatrix<double>("big", big); });
  EXPECT_TRUE(
      (BundleReader(path).Section("ppf").ReadMatrix<double>("big", 20000, 3).array() == big.array())
          .all());
}

// Streaming reads see every row once, in order, in blocks of whole chunks,
// with the values ReadMatrix / ReadVector return; and check as they do.
TEST_F(BundleTest, RowBlocksMatchWholeReads) {
  Eigen::MatrixXi big = Eigen::MatrixXi::Random(50000, 3);  // chunked: 21845 rows per chunk
  Eigen::MatrixXf small = Eigen::MatrixXf::Random(7, 3);    // contiguous
  std::vector<std::int32_t> line(70000);
  for (std::size_t i = 0; i < line.size(); ++i) line[i] = static_cast<std::int32_t>(i * 7 - 3);
  Eigen::MatrixXf bad = Eigen::MatrixXf::Zero(5000, 3);
  bad(4321, 2) = std::numeric_limits<float>::infinity();
  const fs::path path = Write(Meta(), [&](BundleWriter& w) {
    h5::Group g = w.CreateSection("ppf");
    g.WriteMatrix<std::int32_t>("big", big);
    g.WriteMatrix<float>("small", small);
    g.WriteVector<std::int32_t>("line", line);
    g.WriteMatrix<float>("bad", bad);
  });
  const BundleReader r(path);
  const h5::Group g = r.Section("ppf");
  const auto stream = [&](const std::string& name, std::int64_t rows, std::int64_t cols, auto tag) {
    using T = decltype(tag);
    std::vector<T> values;
    std::vector<std::int64_t> firsts;
    const std::int64_t n = g.ReadRowBlocks<T>(
        name, rows, cols, [&](std::int64_t first, std::int64_t count, const T* v) {
          EXPECT_EQ(first,
                    static_cast<std::int64_t>(values.size()) / std::max<std::int64_t>(cols, 1));
          firsts.push_back(first);
          values.insert(values.end(), v, v + count * std::max<std::int64_t>(cols, 1));
        });
    EXPECT_EQ(n * std::max<std::int64_t>(cols, 1), static_cast<std::int64_t>(values.size()));
    return std::make_pair(values, firsts);
  };
  const auto [big_values, big_firsts] = stream("big", -1, 3, std::int32_t{});
  EXPECT_EQ(big_firsts, (std::vector<std::int64_t>{0, 21845, 43690}));
  const Eigen::MatrixXi big_back =
      Eigen::Map<const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>>(big_values.data(),
                                                                               50000, 3);
  EXPECT_EQ(big_back, big);
  EXPECT_EQ(big_back, g.ReadMatrix<std::int32_t>("big"));
  const auto [small_values, small_firsts] = stream("small", 7, 3, float{});
  EXPECT_EQ(small_firsts, (std::vector<std::int64_t>{0}));
  EXPECT_TRUE(
      (Eigen::Map<const Eigen::Matrix<float, 7, 3, Eigen::RowMajor>>(small_values.data()).array() ==
       small.array())
          .all());
  EXPECT_EQ(stream("line", 70000, 0, std::int32_t{}).first, line);
  const auto ignore = [](std::int64_t, std::int64_t, const auto*) {};
  ExpectThrowsWith([&] { g.ReadRowBlocks<float>("bad", -1, 3, ignore); },
                   "non-finite value at element 12965");
  ExpectThrowsWith([&] { g.ReadRowBlocks<std::int32_t>("big", 49999, 3, ignore); },
                   "expected shape (49999 x 3)");
  ExpectThrowsWith([&] { g.ReadRowBlocks<std::int32_t>("line", -1, 3, ignore); },
                   "expected a 2-D dataset");
  ExpectThrowsWith([&] { g.ReadRowBlocks<float>("big", -1, 3, ignore); },
                   "expected float32, got int32");
  ExpectThrowsWith([&] { g.ReadRowBlocks<float>("none", -1, 3, ignore); },
                   "/ppf/none: missing dataset");
}

TEST_F(BundleTest, RejectsTruncatedFile) {
  const fs::path path = Write(Meta(), [&](BundleWriter& w) {
    w.CreateSection("ppf").WriteMatrix<double>("big", Eigen::MatrixXd::Random(20000, 3));
  });
  const auto size = fs::file_size(path);
  fs::resize_file(path, size / 2);
  ExpectThrowsWith(
      [&] {
        BundleReader r(path);
        ReadCollisionGeometry(r.Section("ppf"));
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
    h5::Group c = w.CreateSection("collision");
    WriteCollisionGeometry(c, g);
  });
  const BundleReader r(path);
  ExpectThrowsWith([&] { ReadCollisionGeometry(r.Section("collision")); },
                   "/collision/mesh_vertices: non-finite");
}

TEST_F(BundleTest, RejectsWrongShapesAndMissingParts) {
  const fs::path path = Write(Meta(), [&](BundleWriter& w) {
    h5::Group c = w.CreateSection("collision");
    c.WriteMatrix<double>("mesh_vertices", Eigen::MatrixXd::Zero(4, 2));
  });
  const BundleReader r(path);
  ExpectThrowsWith([&] { ReadCollisionGeometry(r.Section("collision")); },
                   "expected shape (* x 3), got (4 x 2)");
  ExpectThrowsWith([&] { r.Section("grasps"); }, "no 'grasps' section");
  ExpectThrowsWith([&] { BundleReader missing(dir_ / "missing.h5"); }, "missing.h5");
  const fs::path junk = dir_ / "junk.h5";
  std::ofstream(junk) << "not hdf5";
  ExpectThrowsWith([&] { BundleReader bad(junk); }, "not an HDF5 file");
}

TEST_F(BundleTest, AbandonedWriteLeavesNoFile) {
  const fs::path path = dir_ / "tetra.h5";
  try {
    BundleWriter w(path, Meta());
    w.CreateSection("ppf").WriteVector<double>("x", {1, 2, 3});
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
