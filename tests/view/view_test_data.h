#pragma once
// Inputs for the viewer's tests, made in the test: a frustum's bundle (PPF
// model, collision mesh and one convex piece, a BADGr box and grasps around
// the frustum) and the simulated Xtion's cloud of that frustum on the table.

#include <filesystem>

namespace kg::testing {

// Writes the bundle of object "frustum" (symmetric about z) to `path`.
void WriteFrustumBundle(const std::filesystem::path& path);
// Writes the camera-frame cloud (metres, PCD) of the frustum standing on the
// simulated table, seen from the default camera pose.
void WriteFrustumSceneCloud(const std::filesystem::path& path);

}  // namespace kg::testing
