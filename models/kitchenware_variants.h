#pragma once
// Procedural variants of the shipped kitchenware that the shipped models do
// not know: the same generators' objects with changed proportions (a jar is
// a soda can 40 % wider and 10 % shorter, a pot a bowl 25 % narrower and
// 2.2 x taller, ...). Each differs from its source by at least 30 % in some
// dimension. They are the "unknown" objects of open-set recognition: the
// calibration of the verification threshold (`kgrasp bench openset`), the
// unknown-object rates of `kgrasp bench ppf`, and the distractors of the
// mixed-scene experiment.

#include <string>
#include <vector>

#include "models/kitchenware.h"

namespace kg {

// "jar", "tall_tin", "pot", "wide_tumbler", "big_mug", "flute", in that order.
std::vector<std::string> KitchenwareVariantNames();

// Builds one variant: its source object scaled by (s_xy, s_xy, s_z) about
// the origin (mesh, convex pieces, cavity probes, sizes; the volume by
// s_xy^2 s_z), renamed, its spec extended with the source and the scales.
// Throws kg::ArgumentError listing the valid names for an unknown name.
KitchenObject MakeKitchenwareVariant(const std::string& name);

}  // namespace kg
