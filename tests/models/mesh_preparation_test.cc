// The object frame and the whole preparation of a mesh file: a procedural
// object moved off its axis, turned Y-up and written in millimetres must come
// back to the same frame (up to a yaw for a symmetric object), and a size
// that cannot be kitchenware is an error naming the unit that would fit.

#include "models/mesh_preparation.h"

#include <gtest/gtest.h>

#include <random>

#include "models/kitchenware.h"
#include "models/mesh_export.h"
#include "runtime/common/error.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

namespace fs = std::filesystem;

// X_FO of a file that holds the object Y-up, yawed, off its axis, above the origin.
Pose YUpPose() {
  const Eigen::Matrix3d z_to_y = AxisAngle(Eigen::Vector3d::UnitX(), -M_PI / 2);  // z_O -> +y_F
  return MakePose(z_to_y * AxisAngle(Eigen::Vector3d::UnitZ(), 0.7),
                  Eigen::Vector3d(0.031, 0.052, -0.024));
}

fs::path WriteMillimetreStl(const KitchenObject& obj, const Pose& X_FO, const std::string& tag) {
  const fs::path path = testing::FreshTempDir(tag) / (obj.name + "_mm_yup.stl");
  WriteMeshFile(path, Scaled(Transformed(obj.mesh, X_FO), 1000.0), MeshFileFormat::kStl);
  return path;
}

TEST(ObjectFrame, AMovedTurnedMillimetreGlassComesBackToItsFrame) {
  const KitchenObject glass = MakeKitchenObject("wine_glass");
  const Pose X_FO = YUpPose();
  const PreparedMesh p = PrepareMesh(WriteMillimetreStl(glass, X_FO, "frame_glass"));
  const MeshPreparationReport& r = p.report;
  EXPECT_TRUE(r.units_guessed);
  EXPECT_EQ(r.units, "mm");
  EXPECT_EQ(p.symmetry, Symmetry::kContinuousZ) << r.frame.BriefReport();
  EXPECT_FALSE(r.frame.up_ambiguous);
  // X_OO' = X_OF X_FO must be a yaw about z (any angle) with no translation.
  const Pose X = r.frame.X_OF * X_FO;
  EXPECT_GT(X.linear().col(2).z(), std::cos(0.5 * M_PI / 180.0)) << X.matrix();
  EXPECT_LT(X.translation().norm(), 0.5e-3) << X.translation().transpose();
  EXPECT_LT(r.frame.fit_residual, 1.5e-3);  // the facets' normals are not exactly radial
  EXPECT_NEAR(r.frame.axis_offset, Eigen::Vector2d(0.031, -0.024).norm(), 0.5e-3);
  // The same object: volume and height as built (STL rounds to float32).
  EXPECT_NEAR(SignedVolume(p.mesh), SignedVolume(glass.mesh), 1e-3 * SignedVolume(glass.mesh));
  EXPECT_NEAR(BoundingBox(p.mesh).max().z(), BoundingBox(glass.mesh).max().z(), 0.2e-3);
  EXPECT_NEAR(BoundingBox(p.mesh).min().z(), 0.0, 1e-9);
}

TEST(ObjectFrame, AMugIsNotSymmetricButKeepsItsBodyAxis) {
  const KitchenObject mug = MakeKitchenObject("mug");
  const Pose X_FO = YUpPose();
  MeshPreparationOptions o;
  o.units = MeshUnits::kMillimetres;
  const PreparedMesh p = PrepareMesh(WriteMillimetreStl(mug, X_FO, "frame_mug"), o);
  EXPECT_EQ(p.symmetry, Symmetry::kNone) << p.report.frame.BriefReport();
  EXPECT_FALSE(p.report.frame.symmetric);
  const Pose X = p.report.frame.X_OF * X_FO;
  EXPECT_GT(X.linear().col(2).z(), std::cos(2.0 * M_PI / 180.0)) << X.matrix();
  EXPECT_LT(X.translation().norm(), 2e-3) << X.translation().transpose();
}

// The object as a scanner gives it: its rim squeezed oval by `ovality` (x
// wider and y narrower by that fraction) and every vertex moved by Gaussian
// noise of `noise` metres, seeded.
TriangleMesh Scanned(const TriangleMesh& mesh, double ovality, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, noise);
  TriangleMesh out = mesh;
  for (Eigen::Index v = 0; v < out.num_vertices(); ++v) {
    out.vertices(0, v) *= 1.0 + ovality;
    out.vertices(1, v) *= 1.0 - ovality;
    for (int k = 0; k < 3; ++k) out.vertices(k, v) += gauss(rng);
  }
  return out;
}

// Scans of one cup differ by their noise and by how oval the cup was
// squeezed: the decision must hold across them with a margin, not flip
// at a threshold the noise reaches (the YCB cup: 2.9 % of its turned
// surface misses it by more than the 2.5 mm tolerance; squeezed 4 % oval,
// this cup misses by more than 2.5 mm in 3.9-4.8 % of its turned samples
// and by more than 5 mm in none), and a handle must still make a mug
// asymmetric by a margin (5.2 % beyond 5 mm).
TEST(ObjectFrame, TheSymmetryDecisionHoldsAcrossScansOfACup) {
  const KitchenObject cup = MakeKitchenObject("tapered_cup");
  ObjectFrameOptions o;
  for (double ovality : {0.0, 0.02, 0.04}) {
    for (unsigned seed : {1u, 2u, 3u}) {
      const ObjectFrameResult f = FindObjectFrame(Scanned(cup.mesh, ovality, 0.0004, seed), o);
      EXPECT_TRUE(f.symmetric) << "ovality " << ovality << ", seed " << seed << "\n"
                               << f.BriefReport();
      EXPECT_LT(f.symmetry_outliers_wide, 0.5 * o.symmetry_max_outliers)
          << "ovality " << ovality << ", seed " << seed << "\n"
          << f.BriefReport();
    }
  }
  const KitchenObject mug = MakeKitchenObject("mug");
  for (unsigned seed : {1u, 2u}) {
    const ObjectFrameResult f = FindObjectFrame(Scanned(mug.mesh, 0.01, 0.0004, seed), o);
    EXPECT_FALSE(f.symmetric) << f.BriefReport();
    EXPECT_GT(f.symmetry_outliers_wide, 1.3 * o.symmetry_max_outliers) << f.BriefReport();
  }
}

TEST(ObjectFrame, AGivenUpAxisAndSymmetryAreKept) {
  const KitchenObject glass = MakeKitchenObject("wine_glass");
  MeshPreparationOptions o;
  o.up_F = ParseUpAxis("y");
  o.symmetry = Symmetry::kNone;
  const PreparedMesh p = PrepareMesh(WriteMillimetreStl(glass, YUpPose(), "frame_given"), o);
  EXPECT_TRUE(p.report.frame.up_given);
  EXPECT_TRUE(p.report.frame.symmetry_given);
  EXPECT_EQ(p.symmetry, Symmetry::kNone);
  EXPECT_TRUE(p.report.frame.symmetric);  // still measured
  const Pose X = p.report.frame.X_OF * YUpPose();
  EXPECT_GT(X.linear().col(2).z(), std::cos(0.5 * M_PI / 180.0));
  // Upside down, told so: z of O follows the given axis.
  o.up_F = ParseUpAxis("-y");
  const PreparedMesh down = PrepareMesh(WriteMillimetreStl(glass, YUpPose(), "frame_down"), o);
  EXPECT_LT((down.report.frame.X_OF * YUpPose()).linear().col(2).z(), -0.99);
}

TEST(ObjectFrame, ParsesUpAxes) {
  EXPECT_FALSE(ParseUpAxis("auto").has_value());
  EXPECT_EQ(*ParseUpAxis("-z"), -Eigen::Vector3d::UnitZ());
  EXPECT_EQ(*ParseUpAxis("x"), Eigen::Vector3d::UnitX());
  EXPECT_THROW(ParseUpAxis("up"), ArgumentError);
}

// Expects PrepareMesh to throw kg::InputError naming the file and containing every `part`.
void ExpectPrepareError(const fs::path& path, const MeshPreparationOptions& o,
                        const std::vector<std::string>& parts) {
  try {
    PrepareMesh(path, o);
    ADD_FAILURE() << "expected kg::InputError for " << path;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    for (const std::string& part : parts) EXPECT_NE(what.find(part), std::string::npos) << what;
  }
}

TEST(MeshPreparation, ASizeNoKitchenwareHasIsAnErrorNamingTheUnit) {
  const KitchenObject glass = MakeKitchenObject("wine_glass");
  const fs::path mm = WriteMillimetreStl(glass, YUpPose(), "size_errors");
  MeshPreparationOptions as_m;
  as_m.units = MeshUnits::kMetres;
  ExpectPrepareError(mm, as_m, {"read in m", "--units mm"});

  // 1000 file units across: no unit makes it 2-60 cm.
  const fs::path huge = mm.parent_path() / "huge.stl";
  WriteMeshFile(huge, Scaled(glass.mesh, 1e4), MeshFileFormat::kStl);
  ExpectPrepareError(huge, {}, {"--scale"});
  MeshPreparationOptions scaled;
  scaled.scale = 1e-4;
  const PreparedMesh p = PrepareMesh(huge, scaled);
  EXPECT_EQ(p.report.units, "scale");
  EXPECT_NEAR(p.report.largest_side, BoundingBox(glass.mesh).sizes().maxCoeff(), 1e-6);
}

TEST(MeshPreparation, TheReportIsJsonWithWhatWasRepaired) {
  const KitchenObject can = MakeKitchenObject("soda_can");
  const fs::path path = testing::FreshTempDir("prep_json") / "can.obj";
  WriteMeshFile(path, can.mesh, MeshFileFormat::kObj);
  const PreparedMesh p = PrepareMesh(path);
  const std::string j = p.report.ToJson();
  for (const char* key : {"\"repair\"", "\"frame\"", "\"units_reason\"", "\"fit_residual_m\"",
                          "\"axis_offset_m\"", "\"vertices_welded\""})
    EXPECT_NE(j.find(key), std::string::npos) << key;
  EXPECT_EQ(p.report.units, "m");
  EXPECT_TRUE(p.report.repair.untouched());
  // A can is closed at both ends: up is ambiguous and the file's +z is kept.
  EXPECT_TRUE(p.report.frame.up_ambiguous);
  EXPECT_GT(p.report.frame.axis_F.z(), 0.999);
}

}  // namespace
}  // namespace kg
