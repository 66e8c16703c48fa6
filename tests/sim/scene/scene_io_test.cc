#include "sim/scene/scene_io.h"

#include <gtest/gtest.h>

#include <fstream>

#include "runtime/common/error.h"
#include "sim/scene/camera_placement.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

// The message of the kg::InputError that parsing `text` throws ("" if none).
std::string ParseError(const std::string& text) {
  try {
    ParseScene(text, "s.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneIoTest, ParsesEveryField) {
  const Scene s = ParseScene(R"({
    "seed": 7,
    "table": {"height": 0.7, "centre": [0.5, 0.1], "size": [0.9, 1.1], "thickness": 0.03},
    "arm_base": {"position": [0, 0, 0.7], "rpy": [0, 0, 0.5]},
    "camera": {"position": [0, 0, 1.5], "look_at": [0.5, 0, 0.7]},
    "objects": [
      {"name": "mug", "position": [0.55, 0.1], "rpy": [0.1, -0.2, 0.3]},
      {"name": "glass", "position": [0.5, -0.2, 0.8], "quaternion": [2, 0, 0, 2]}
    ]})",
                             "s.json");
  EXPECT_EQ(s.seed, 7u);
  EXPECT_DOUBLE_EQ(s.table.height, 0.7);
  EXPECT_TRUE(s.table.centre.isApprox(Eigen::Vector2d(0.5, 0.1)));
  EXPECT_TRUE(s.table.size.isApprox(Eigen::Vector2d(0.9, 1.1)));
  EXPECT_DOUBLE_EQ(s.table.thickness, 0.03);
  EXPECT_TRUE(s.X_WB.linear().isApprox(AxisAngle(Eigen::Vector3d::UnitZ(), 0.5)));
  EXPECT_TRUE(s.X_WC.isApprox(LookAt(Eigen::Vector3d(0, 0, 1.5), Eigen::Vector3d(0.5, 0, 0.7))));
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].name, "mug");
  // A 2-D position stands the object on the table.
  EXPECT_TRUE(s.objects[0].X_WO.translation().isApprox(Eigen::Vector3d(0.55, 0.1, 0.7)));
  const Eigen::Matrix3d rpy = AxisAngle(Eigen::Vector3d::UnitZ(), 0.3) *
                              AxisAngle(Eigen::Vector3d::UnitY(), -0.2) *
                              AxisAngle(Eigen::Vector3d::UnitX(), 0.1);
  EXPECT_TRUE(s.objects[0].X_WO.linear().isApprox(rpy, 1e-12));
  // [w, x, y, z], normalised: 90 deg about z.
  EXPECT_TRUE(
      s.objects[1].X_WO.linear().isApprox(AxisAngle(Eigen::Vector3d::UnitZ(), M_PI / 2), 1e-12));
  EXPECT_NEAR(s.objects[1].X_WO.translation().z(), 0.8, 1e-15);
}

TEST(SceneIoTest, DefaultsAndDefaultCamera) {
  const Scene s = ParseScene(R"({"objects": []})", "s.json");
  const Scene defaults;
  EXPECT_EQ(s.seed, 0u);
  EXPECT_EQ(s.table.height, defaults.table.height);
  EXPECT_TRUE(s.X_WB.isApprox(defaults.X_WB));
  EXPECT_TRUE(s.X_WC.isApprox(DefaultCameraPose(s.table, s.X_WB)));
  EXPECT_TRUE(s.objects.empty());
}

TEST(SceneIoTest, RoundTripsThroughAFile) {
  Scene s;
  s.seed = 42;
  s.table.height = 0.72;
  s.X_WB = MakePose(AxisAngle(Eigen::Vector3d(0.2, 0.3, 1), 1.1), Eigen::Vector3d(0.1, 0.2, 0.72));
  s.X_WC = LookAt(Eigen::Vector3d(0.1, 0.3, 1.6), Eigen::Vector3d(0.6, 0, 0.72));
  for (int i = 0; i < 3; ++i) {
    SceneObject o;
    o.name = "obj" + std::to_string(i);
    o.X_WO = MakePose(AxisAngle(Eigen::Vector3d(i, 1, 2), 0.4 + i),
                      Eigen::Vector3d(0.4 + 0.1 * i, -0.1 * i, 0.72));
    s.objects.push_back(o);
  }
  // Gimbal lock: pitch = -90 deg.
  s.objects[2].X_WO.linear() =
      AxisAngle(Eigen::Vector3d::UnitY(), -M_PI / 2) * AxisAngle(Eigen::Vector3d::UnitX(), 0.3);
  const auto path = testing::FreshTempDir("scene_io") / "scene.json";
  WriteSceneFile(s, path);
  const Scene r = ReadSceneFile(path);
  EXPECT_EQ(r.seed, 42u);
  EXPECT_DOUBLE_EQ(r.table.height, 0.72);
  EXPECT_TRUE(r.X_WB.isApprox(s.X_WB, 1e-12));
  EXPECT_TRUE(r.X_WC.isApprox(s.X_WC, 1e-12));
  ASSERT_EQ(r.objects.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(r.objects[i].name, s.objects[i].name);
    EXPECT_TRUE(r.objects[i].X_WO.isApprox(s.objects[i].X_WO, 1e-12)) << i;
  }
}

TEST(SceneIoTest, ErrorsNameTheFileAndTheField) {
  EXPECT_NE(ParseError("{").find("s.json: not valid JSON"), std::string::npos);
  EXPECT_NE(ParseError("[]").find("s.json: expected a JSON object"), std::string::npos);
  EXPECT_NE(ParseError(R"({"seed": 1})").find("s.json: objects: missing"), std::string::npos);
  EXPECT_NE(ParseError(R"({"objects": [], "tabel": {}})").find("s.json: tabel: unknown field"),
            std::string::npos);
  EXPECT_NE(ParseError(R"({"objects": [{"name": "mug", "position": [1]}]})")
                .find("s.json: objects[0].position: expected an array of 2 or 3 numbers"),
            std::string::npos);
  EXPECT_NE(ParseError(R"({"objects": [{"position": [1, 2]}]})").find("objects[0].name"),
            std::string::npos);
  EXPECT_NE(ParseError(R"({"objects": [{"name": "a", "position": [1, 2], "rpy": [0, 0, "x"]}]})")
                .find("objects[0].rpy[2]: expected a number"),
            std::string::npos);
  EXPECT_NE(ParseError(R"({"objects": [{"name": "a", "position": [1, 2], "rpy": [0, 0, 0],
                                       "quaternion": [1, 0, 0, 0]}]})")
                .find("at most one of"),
            std::string::npos);
  EXPECT_NE(ParseError(R"({"objects": [{"name": "a", "position": [1, 2], "look_at": [0, 0, 0]}]})")
                .find("objects[0].look_at: unknown field"),
            std::string::npos);
  EXPECT_NE(ParseError(R"({"objects": [], "camera": {"position": [0, 0, 1]}, "seed": -3})")
                .find("seed: expected an unsigned integer"),
            std::string::npos);
  EXPECT_NE(
      ParseError(R"({"objects": [], "camera": {"position": [0, 0, 2], "look_at": [0, 0, 0]}})")
          .find("camera.look_at: "),
      std::string::npos);
  EXPECT_NE(ParseError(R"({"objects": [], "table": {"size": [1, 0]}})").find("table.size"),
            std::string::npos);
  EXPECT_NE(ParseError(R"({"objects": [], "arm_base": {"rpy": [0, 0, 0]}})")
                .find("arm_base: missing field 'position'"),
            std::string::npos);
  try {
    ReadSceneFile("/nonexistent/scene.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.json"), std::string::npos);
  }
}

// Found by the scene fuzzer: a number too large for a double threw
// nlohmann's out_of_range past the parser (std::terminate).
TEST(SceneIoTest, ANumberOverflowIsAnInputError) {
  try {
    ParseScene("7E999", "big.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("big.json: not valid JSON"), std::string::npos)
        << e.what();
  }
}

TEST(SceneIoTest, FailedWriteLeavesNoFile) {
  const auto dir = testing::FreshTempDir("scene_io_fail");
  EXPECT_THROW(WriteSceneFile(Scene{}, dir / "missing_folder" / "s.json"), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace kg
