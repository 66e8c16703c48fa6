#include "sim/scene/scene_io.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"
#include "sim/scene/camera_placement.h"

namespace kg {
namespace {

using nlohmann::json;

// R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d FromRollPitchYaw(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Inverse of FromRollPitchYaw, pitch in [-pi/2, pi/2] (atan2 keeps it accurate
// near +-pi/2, where asin would not); at pitch = +-pi/2 roll is 0.
Eigen::Vector3d ToRollPitchYaw(const Eigen::Matrix3d& R) {
  const double cos_pitch = std::hypot(R(0, 0), R(1, 0));
  const double pitch = std::atan2(-R(2, 0), cos_pitch);
  if (cos_pitch < 1e-12) return {0.0, pitch, std::atan2(-R(0, 1), R(1, 1))};
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

// Reads JSON values, naming "<source>: <path>" in every error.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const std::string& path, const std::string& what) const {
    throw InputError(source_ + ": " + path + ": " + what);
  }

  void CheckObject(const json& j, const std::string& path,
                   const std::set<std::string>& allowed) const {
    if (!j.is_object()) Fail(path, "expected a JSON object");
    for (const auto& [key, value] : j.items()) {
      if (allowed.count(key) == 0) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        Fail(path.empty() ? key : path + "." + key, "unknown field (expected one of " + list + ")");
      }
    }
  }

  double Number(const json& j, const std::string& path) const {
    if (!j.is_number()) Fail(path, "expected a number");
    const double x = j.get<double>();
    if (!std::isfinite(x)) Fail(path, "expected a finite number");
    return x;
  }

  double Positive(const json& j, const std::string& path) const {
    const double x = Number(j, path);
    if (!(x > 0)) Fail(path, "expected a positive number, got " + j.dump());
    return x;
  }

  Eigen::VectorXd Numbers(const json& j, const std::string& path, int min_size,
                          int max_size) const {
    const std::string expected = min_size == max_size
                                     ? std::to_string(min_size)
                                     : std::to_string(min_size) + " or " + std::to_string(max_size);
    if (!j.is_array() || static_cast<int>(j.size()) < min_size ||
        static_cast<int>(j.size()) > max_size) {
      Fail(path, "expected an array of " + expected + " numbers");
    }
    Eigen::VectorXd v(j.size());
    for (size_t i = 0; i < j.size(); ++i) v[i] = Number(j[i], path + "[" + std::to_string(i) + "]");
    return v;
  }

  // A pose object with the fields `allowed` besides the pose's own;
  // `default_z` (when finite) allows a 2-D position.
  Pose ReadPose(const json& j, const std::string& path, std::set<std::string> allowed,
                double default_z = std::numeric_limits<double>::quiet_NaN(),
                bool allow_look_at = false) const {
    allowed.insert({"position", "rpy", "quaternion"});
    if (allow_look_at) allowed.insert("look_at");
    CheckObject(j, path, allowed);
    if (!j.contains("position")) Fail(path, "missing field 'position'");
    const int min_size = std::isfinite(default_z) ? 2 : 3;
    const Eigen::VectorXd p = Numbers(j["position"], path + ".position", min_size, 3);
    const Eigen::Vector3d position(p[0], p[1], p.size() == 3 ? p[2] : default_z);
    int orientations = 0;
    for (const char* key : {"rpy", "quaternion", "look_at"}) orientations += j.contains(key);
    if (orientations > 1) Fail(path, "give at most one of 'rpy', 'quaternion', 'look_at'");
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    if (j.contains("rpy")) {
      R = FromRollPitchYaw(Numbers(j["rpy"], path + ".rpy", 3, 3));
    } else if (j.contains("quaternion")) {
      const Eigen::VectorXd q = Numbers(j["quaternion"], path + ".quaternion", 4, 4);
      if (q.norm() < 1e-6) Fail(path + ".quaternion", "has zero length");
      R = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    } else if (j.contains("look_at")) {
      const Eigen::Vector3d target = Numbers(j["look_at"], path + ".look_at", 3, 3);
      try {
        return LookAt(position, target);
      } catch (const ArgumentError& e) {
        Fail(path + ".look_at", e.what());
      }
    }
    return MakePose(R, position);
  }

  Table ReadTable(const json& j) const {
    CheckObject(j, "table", {"height", "centre", "size", "thickness"});
    Table t;
    if (j.contains("height")) t.height = Number(j["height"], "table.height");
    if (j.contains("centre")) t.centre = Numbers(j["centre"], "table.centre", 2, 2);
    if (j.contains("size")) {
      t.size = Numbers(j["size"], "table.size", 2, 2);
      if (!(t.size.minCoeff() > 0)) Fail("table.size", "expected positive extents");
    }
    if (j.contains("thickness")) t.thickness = Positive(j["thickness"], "table.thickness");
    return t;
  }

 private:
  std::string source_;
};

json PoseJson(const Pose& X) {
  const Eigen::Vector3d p = X.translation();
  const Eigen::Vector3d rpy = ToRollPitchYaw(X.linear());
  return {{"position", {p.x(), p.y(), p.z()}}, {"rpy", {rpy.x(), rpy.y(), rpy.z()}}};
}

}  // namespace

Scene ParseScene(const std::string& text, const std::string& source) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number overflow
    throw InputError(source + ": not valid JSON: " + e.what());
  }
  const Reader in(source);
  if (!root.is_object()) throw InputError(source + ": expected a JSON object at the top level");
  in.CheckObject(root, "", {"seed", "table", "arm_base", "camera", "objects"});
  Scene scene;
  if (root.contains("seed")) {
    const json& s = root["seed"];
    if (!s.is_number_integer() || s.get<std::int64_t>() < 0 ||
        s.get<std::int64_t>() > std::numeric_limits<unsigned>::max()) {
      in.Fail("seed", "expected an unsigned integer, got " + s.dump());
    }
    scene.seed = s.get<unsigned>();
  }
  if (root.contains("table")) scene.table = in.ReadTable(root["table"]);
  scene.X_WB = DefaultArmBase(scene.table);
  if (root.contains("arm_base")) scene.X_WB = in.ReadPose(root["arm_base"], "arm_base", {});
  if (root.contains("camera")) {
    scene.X_WC =
        in.ReadPose(root["camera"], "camera", {}, std::numeric_limits<double>::quiet_NaN(), true);
  } else {
    scene.X_WC = DefaultCameraPose(scene.table, scene.X_WB);
  }
  if (!root.contains("objects")) in.Fail("objects", "missing (give [] for an empty table)");
  const json& objects = root["objects"];
  if (!objects.is_array()) in.Fail("objects", "expected an array");
  for (size_t i = 0; i < objects.size(); ++i) {
    const std::string path = "objects[" + std::to_string(i) + "]";
    const json& o = objects[i];
    in.CheckObject(o, path, {"name", "position", "rpy", "quaternion"});
    if (!o.contains("name") || !o["name"].is_string() || o["name"].get<std::string>().empty()) {
      in.Fail(path + ".name", "expected a non-empty string");
    }
    SceneObject obj;
    obj.name = o["name"].get<std::string>();
    obj.X_WO = in.ReadPose(o, path, {"name"}, scene.table.height);
    scene.objects.push_back(std::move(obj));
  }
  return scene;
}

Scene ReadSceneFile(const std::filesystem::path& path) {
  std::ifstream file(path);
  if (!file) throw InputError(path.string() + ": cannot open the scene file");
  std::stringstream text;
  text << file.rdbuf();
  return ParseScene(text.str(), path.string());
}

std::string SceneToJson(const Scene& scene) {
  json objects = json::array();
  for (const SceneObject& o : scene.objects) {
    json j = PoseJson(o.X_WO);
    j["name"] = o.name;
    objects.push_back(j);
  }
  const Table& t = scene.table;
  const json root = {{"seed", scene.seed},
                     {"table",
                      {{"height", t.height},
                       {"centre", {t.centre.x(), t.centre.y()}},
                       {"size", {t.size.x(), t.size.y()}},
                       {"thickness", t.thickness}}},
                     {"arm_base", PoseJson(scene.X_WB)},
                     {"camera", PoseJson(scene.X_WC)},
                     {"objects", objects}};
  return root.dump(2) + "\n";
}

void WriteSceneFile(const Scene& scene, const std::filesystem::path& path) {
  WriteFileAtomically(path, SceneToJson(scene));
}

}  // namespace kg
