#include "sim/episode/live_camera.h"

namespace kg {

void LiveCamera::Capture(PointCloud& cloud_C) {
  for (int i = 0; i < world_.num_objects(); ++i) camera_.SetObjectPose(i, world_.ObjectPose(i));
  camera_.Capture(cloud_C);
  if (filter_) filter_(cloud_C);
}

}  // namespace kg
