#include "sim/scene/scene_geometry.h"

#include <gtest/gtest.h>

#include <fstream>

#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/bundle/mesh_section.h"
#include "runtime/common/error.h"
#include "sim/scene/table_mesh.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

TriangleMesh Box(double s, double h) {
  Table t;
  t.height = h;
  t.thickness = h;
  t.centre = Eigen::Vector2d::Zero();
  t.size = Eigen::Vector2d(s, s);
  return TableMesh(t);
}

// Writes <dir>/<file>.h5 for object `name` (its collision section unless `with_collision` is
// false).
void WriteBundle(const std::filesystem::path& dir, const std::string& file, const std::string& name,
                 Symmetry symmetry, bool with_collision = true) {
  BundleMeta meta;
  meta.name = name;
  meta.symmetry = symmetry;
  BundleWriter writer(dir / (file + ".h5"), meta);
  if (with_collision) {
    CollisionGeometry g;
    g.mesh = Box(0.08, 0.1);
    g.convex_pieces = {Box(0.08, 0.05), Box(0.04, 0.1)};
    h5::Group section = writer.CreateSection(kCollisionSection);
    WriteCollisionGeometry(section, g);
  }
  writer.Commit();
}

std::string LoadError(const std::filesystem::path& dir, const std::string& name) {
  try {
    LoadObjectGeometry(dir, name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneGeometryTest, LoadsMeshPiecesAndSymmetryOncePerName) {
  const auto dir = testing::FreshTempDir("scene_geometry");
  WriteBundle(dir, "can", "can", Symmetry::kContinuousZ);
  WriteBundle(dir, "block", "block", Symmetry::kNone);
  Scene scene;
  for (const char* name : {"can", "block", "can"}) {
    scene.objects.push_back(SceneObject{});
    scene.objects.back().name = name;
  }
  LoadSceneGeometry(scene, dir);
  for (const SceneObject& o : scene.objects) {
    EXPECT_EQ(o.geometry.mesh.num_faces(), 12) << o.name;
    EXPECT_EQ(o.geometry.convex_pieces.size(), 2u);
    EXPECT_TRUE(o.geometry.mesh.vertices.isApprox(Box(0.08, 0.1).vertices));
  }
  EXPECT_EQ(scene.objects[0].symmetry, Symmetry::kContinuousZ);
  EXPECT_EQ(scene.objects[1].symmetry, Symmetry::kNone);
  EXPECT_EQ(scene.objects[2].symmetry, Symmetry::kContinuousZ);
}

TEST(SceneGeometryTest, ErrorsNameTheBundle) {
  const auto dir = testing::FreshTempDir("scene_geometry_errors");
  EXPECT_NE(LoadError(dir, "mug").find((dir / "mug.h5").string() + ": no bundle for object 'mug'"),
            std::string::npos);
  WriteBundle(dir, "cup", "glass", Symmetry::kNone);
  EXPECT_NE(LoadError(dir, "cup").find("holds object 'glass', expected 'cup'"), std::string::npos);
  WriteBundle(dir, "bare", "bare", Symmetry::kNone, false);
  EXPECT_NE(LoadError(dir, "bare").find("bare.h5"), std::string::npos);
  std::ofstream(dir / "junk.h5") << "not hdf5";
  EXPECT_NE(LoadError(dir, "junk").find("junk.h5"), std::string::npos);

  Scene scene;
  scene.objects.resize(2);
  scene.objects[0].name = "cup";
  scene.objects[1].name = "mug";
  WriteBundle(dir, "cup", "cup", Symmetry::kNone);
  try {
    LoadSceneGeometry(scene, dir);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene object 1 ('mug')"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kg
