#pragma once
// Writes a GraspSet into the /grasps section of a bundle, in the layout
// documented in runtime/grasp/grasp_set_reader.h (which reads it back).

#include "runtime/bundle/h5.h"
#include "runtime/grasp/grasp_set.h"

namespace kg {

// `section` is the (empty) group created by BundleWriter::CreateSection(kGraspSectionName).
void WriteGraspSet(h5::Group& section, const GraspSet& grasps);

}  // namespace kg
