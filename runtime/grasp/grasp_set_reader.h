#pragma once
// Transitional, for cli/cmd_graspdb_build.cc and cli/cmd_sim_grasp.cc, which
// include this header and name kGraspSectionName. The grasp set's reader and
// writer are declared in grasp_set_io.h, the section's name in
// runtime/bundle/bundle_sections.h: delete this file once cli/ includes those.

#include "runtime/bundle/bundle_sections.h"
#include "runtime/grasp/grasp_set_io.h"

namespace kg {

// The /grasps section's name: kGraspSection.
inline constexpr const char* kGraspSectionName = kGraspSection;

}  // namespace kg
