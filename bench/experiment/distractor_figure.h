#pragma once
// The mixed-scene experiment's picture: per target object its episodes,
// successes and grasps of a distractor; per distractor how often it stood
// on the table, was named as a known object and was grasped.

#include <filesystem>

#include "bench/experiment/experiment.h"

namespace kg {

// Throws kg::ArgumentError for a summary without distractor episodes and
// kg::InputError naming the file when it cannot be written.
void WriteDistractorFigure(const ExperimentSummary& summary, const std::filesystem::path& png);

}  // namespace kg
