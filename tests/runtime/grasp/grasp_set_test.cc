// The runtime's grasp types: WSG 50 geometry, GraspSet validation and order,
// and the /grasps bundle section read back after writing, or rejected when
// corrupt.

#include "runtime/grasp/grasp_set.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/bundle_seal.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/common/error.h"
#include "runtime/grasp/grasp_set_io.h"
#include "runtime/grasp/wsg50_geometry.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

Grasp MakeGrasp(double score, int box) {
  Grasp g;
  g.X_OG = MakePose(AxisAngle(Eigen::Vector3d(0.3, -1, 2), 0.4 + score),
                    Eigen::Vector3d(0.01, -0.02, 0.05));
  g.standoff = 0.06;
  g.opening = 0.08;
  g.width = 0.07;
  g.contact_a_O = Eigen::Vector3d(-0.03, 0, 0.05);
  g.contact_b_O = Eigen::Vector3d(0.04, 0, 0.05);
  g.normal_a_O = -Eigen::Vector3d::UnitX();
  g.normal_b_O = Eigen::Vector3d::UnitX();
  g.score = score;
  g.force_closure = score > 0.5;
  g.box = box;
  g.face = 3;
  g.shift = -0.002;
  return g;
}

std::vector<OrientedBox> TwoBoxes() {
  OrientedBox a, b;
  a.half_extents = Eigen::Vector3d(0.04, 0.04, 0.05);
  a.X_FB = Translation(Eigen::Vector3d(0, 0, 0.05));
  b.half_extents = Eigen::Vector3d(0.01, 0.005, 0.03);
  b.X_FB = MakePose(AxisAngle(Eigen::Vector3d::UnitZ(), 0.1), Eigen::Vector3d(0.055, 0, 0.05));
  return {a, b};
}

TEST(Wsg50Geometry, PartsSitWhereTheToolFrameSays) {
  const Wsg50Geometry g;
  std::string why;
  ASSERT_TRUE(g.IsValid(&why)) << why;
  const OrientedBox a = g.FingerBox(Finger::kA, 0.06), b = g.FingerBox(Finger::kB, 0.06);
  // Pad faces at -/+ opening/2, fingertips at tip_z, finger bases on the palm.
  EXPECT_NEAR(a.center().x() + a.half_extents.x(), -0.03, 1e-12);
  EXPECT_NEAR(b.center().x() - b.half_extents.x(), 0.03, 1e-12);
  EXPECT_NEAR(a.center().z() + a.half_extents.z(), g.tip_z(), 1e-12);
  EXPECT_NEAR(a.center().z() - a.half_extents.z(), g.palm_face_z(), 1e-12);
  const OrientedBox palm = g.PalmBox();
  EXPECT_NEAR(palm.center().z() + palm.half_extents.z(), g.palm_face_z(), 1e-12);
  EXPECT_NEAR(g.X_GF().translation().z(), g.palm_face_z() - g.palm_size.z(), 1e-12);
  EXPECT_NEAR(g.X_GF().translation().z(), -0.1225, 1e-12);
  // Sweeping extends the parts backwards only.
  const OrientedBox swept = g.PalmBox(0.05);
  EXPECT_NEAR(swept.center().z() + swept.half_extents.z(), g.palm_face_z(), 1e-12);
  EXPECT_NEAR(2 * swept.half_extents.z(), g.palm_size.z() + 0.05, 1e-12);
  EXPECT_THROW(g.FingerBox(Finger::kA, 0.111), ArgumentError);
  Wsg50Geometry bad;
  bad.pad_length = 0.1;
  EXPECT_FALSE(bad.IsValid(&why));
}

TEST(GraspSet, SortsBestFirstAndValidates) {
  const GraspSet set({MakeGrasp(0.2, 0), MakeGrasp(0.9, 1), MakeGrasp(0.5, 0)}, TwoBoxes(), {});
  ASSERT_EQ(set.size(), 3u);
  EXPECT_EQ(set[0].score, 0.9);
  EXPECT_EQ(set[2].score, 0.2);
  EXPECT_EQ(set.CountForceClosure(), 1u);
  EXPECT_NEAR(set[0].approach_O().norm(), 1.0, 1e-12);
  EXPECT_NEAR((set[0].X_OP().translation() - set[0].X_OG.translation()).norm(), 0.06, 1e-12);

  Grasp wide = MakeGrasp(0.5, 0);
  wide.opening = 0.12;
  EXPECT_THROW(GraspSet({wide}, TwoBoxes(), {}), ArgumentError);
  Grasp bad_box = MakeGrasp(0.5, 2);
  EXPECT_THROW(GraspSet({bad_box}, TwoBoxes(), {}), ArgumentError);
  Grasp skew = MakeGrasp(0.5, 0);
  skew.X_OG.linear()(0, 1) += 0.01;
  EXPECT_THROW(GraspSet({skew}, TwoBoxes(), {}), ArgumentError);
  Grasp width = MakeGrasp(0.5, 0);
  width.width = 0.09;
  EXPECT_THROW(GraspSet({width}, TwoBoxes(), {}), ArgumentError);
}

// Replaces dataset /grasps/<name> of a committed bundle by a (rows x cols)
// row-major array of `type` (the writer cannot overwrite, so this uses HDF5 directly).
void ReplaceDataset(const std::string& path, const std::string& name, hid_t type, hsize_t rows,
                    hsize_t cols, const void* data) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t g = H5Gopen2(f, "/grasps", H5P_DEFAULT);
  ASSERT_GE(H5Ldelete(g, name.c_str(), H5P_DEFAULT), 0);
  const hsize_t dims[2] = {rows, cols};
  const hid_t space = H5Screate_simple(cols > 0 ? 2 : 1, dims, nullptr);
  const hid_t ds = H5Dcreate2(g, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), 0);
  H5Dclose(ds);
  H5Sclose(space);
  H5Gclose(g);
  H5Fclose(f);
  SealBundleFile(path);  // sealed again, so the section reader is what refuses it
}

class GraspSetBundle : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::FreshTempDir("grasp_set"); }

  // Writes a bundle whose /grasps section is `set`, then lets `edit` spoil it.
  std::string Write(const GraspSet& set, const std::function<void(h5::Group&)>& edit = {}) {
    const std::string path = (dir_ / "obj.h5").string();
    BundleMeta meta;
    meta.name = "obj";
    BundleWriter w(path, meta);
    {
      h5::Group s = w.CreateSection(kGraspSection);
      WriteGraspSet(s, set);
      if (edit) edit(s);
    }
    w.Commit();
    return path;
  }

  std::string ReadError(const std::string& path) {
    try {
      ReadGraspSet(BundleReader(path).Section(kGraspSection));
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }

  std::filesystem::path dir_;
};

TEST_F(GraspSetBundle, RoundTrips) {
  GraspSetInfo info;
  info.friction = 0.7;
  info.score_kind = "test score";
  const GraspSet set({MakeGrasp(0.2, 0), MakeGrasp(0.9, 1)}, TwoBoxes(), info);
  const GraspSet back = ReadGraspSet(BundleReader(Write(set)).Section(kGraspSection));
  ASSERT_EQ(back.size(), 2u);
  ASSERT_EQ(back.boxes().size(), 2u);
  EXPECT_EQ(back.info().friction, 0.7);
  EXPECT_EQ(back.info().score_kind, "test score");
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(back[i].X_OG.isApprox(set[i].X_OG, 1e-15));
    EXPECT_EQ(back[i].score, set[i].score);
    EXPECT_EQ(back[i].contact_b_O, set[i].contact_b_O);
    EXPECT_EQ(back[i].force_closure, set[i].force_closure);
    EXPECT_EQ(back[i].box, set[i].box);
    EXPECT_EQ(back[i].shift, set[i].shift);
  }
  EXPECT_TRUE(back.boxes()[1].X_FB.isApprox(set.boxes()[1].X_FB, 1e-15));
  const GraspSet empty =
      ReadGraspSet(BundleReader(Write(GraspSet({}, {}, {}))).Section(kGraspSection));
  EXPECT_TRUE(empty.empty());
}

TEST_F(GraspSetBundle, RejectsCorruptSections) {
  const GraspSet set({MakeGrasp(0.2, 0), MakeGrasp(0.9, 1)}, TwoBoxes(), {});
  EXPECT_NE(ReadError(Write(set, [](h5::Group& s) { s.SetAttr("gripper", "robotiq"); }))
                .find("unknown gripper"),
            std::string::npos);
  EXPECT_NE(
      ReadError(Write(set, [](h5::Group& s) { s.SetAttr("count", std::int64_t{3}); })).find("p_OG"),
      std::string::npos);
  std::string path = Write(set);
  const double unsorted[2] = {0.1, 0.9};
  ReplaceDataset(path, "score", H5T_NATIVE_DOUBLE, 2, 0, unsorted);
  EXPECT_NE(ReadError(path).find("not sorted"), std::string::npos) << ReadError(path);
  path = Write(set);
  const double zeros[6] = {0, 0, 0, 0, 0, 0};
  ReplaceDataset(path, "approach", H5T_NATIVE_DOUBLE, 2, 3, zeros);
  EXPECT_NE(ReadError(path).find("disagrees with column 2 of R_OG"), std::string::npos)
      << ReadError(path);
  path = Write(set);
  const double wide[2] = {0.08, 0.2};
  ReplaceDataset(path, "opening", H5T_NATIVE_DOUBLE, 2, 0, wide);
  EXPECT_NE(ReadError(path).find("opening 0.2"), std::string::npos) << ReadError(path);
  path = Write(set);
  const std::int32_t boxes[2] = {0, 7};
  ReplaceDataset(path, "box", H5T_NATIVE_INT32, 2, 0, boxes);
  EXPECT_NE(ReadError(path).find("box index 7"), std::string::npos) << ReadError(path);
  path = Write(set);
  const double nan6[6] = {NAN, 0, 0, 0, 0, 0};
  ReplaceDataset(path, "p_OG", H5T_NATIVE_DOUBLE, 2, 3, nan6);
  EXPECT_NE(ReadError(path).find("p_OG"), std::string::npos) << ReadError(path);
  EXPECT_EQ(ReadError(path).find("expected"), std::string::npos)
      << "a shape error, not a finiteness error";
}

}  // namespace
}  // namespace kg
