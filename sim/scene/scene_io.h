#pragma once
// Scene files: JSON, metres and radians, world frame (z up, table top at
// table.height). Every field but "objects" is optional:
//
//   {
//     "seed": 7,                                  // camera noise seed (unsigned)
//     "table": {"height": 0.75, "centre": [0.6, 0.0], "size": [1.0, 1.2], "thickness": 0.04},
//     "arm_base": {"position": [0, 0, 0.75], "rpy": [0, 0, 0]},
//     "camera": {"position": [0.0, 0.0, 1.55], "look_at": [0.55, 0.0, 0.75]},
//     "objects": [
//       {"name": "mug", "position": [0.55, 0.1], "rpy": [0, 0, 0.3]},
//       {"name": "glass", "position": [0.5, -0.2, 0.75], "quaternion": [1, 0, 0, 0]}
//     ]
//   }
//
// A pose is "position" ([x, y, z]; an object may give [x, y], meaning z =
// table height) and at most one orientation: "rpy" ([roll, pitch, yaw],
// radians, R = Rz(yaw) Ry(pitch) Rx(roll)), "quaternion" ([w, x, y, z],
// normalised on reading) or, for the camera only, "look_at" (a world point;
// see LookAt). No orientation means the identity. Without "camera" the
// camera takes DefaultCameraPose(table, arm base). Unknown fields are errors
// (they are usually typos). The writer emits position + rpy.

#include <filesystem>
#include <string>

#include "sim/scene/scene.h"

namespace kg {

// Parses scene JSON text; `source` names it in errors ("scene.json"). Throws
// kg::InputError "<source>: <field path>: <what is wrong>", e.g.
// "s.json: objects[1].position: expected an array of 2 or 3 numbers".
// Object geometry is left empty (see scene_geometry.h).
Scene ParseScene(const std::string& text, const std::string& source);
// Reads a scene file; throws kg::InputError naming the file.
Scene ReadSceneFile(const std::filesystem::path& path);

// The scene as JSON text (objects' geometry is not written).
std::string SceneToJson(const Scene& scene);
// Writes atomically (temporary file, then rename). Throws kg::InputError
// naming the file when it cannot be written.
void WriteSceneFile(const Scene& scene, const std::filesystem::path& path);

}  // namespace kg
