#pragma once
// The picture of a success-rate experiment (`kgrasp experiment --png`), four
// panels: success rate per object with its 95% Wilson interval; episodes
// per failure cause; perception-to-first-motion latency (thread CPU time)
// per episode, by object, against the 50 ms goal; median and p95 time of
// each perception stage. With faults injected, two more: each fault kind's
// recovered and safely ended shares, and the safety invariants' violations.

#include <filesystem>

#include "bench/experiment/experiment.h"

namespace kg {

// Writes the PNG atomically. Throws kg::ArgumentError for a summary without
// episodes, kg::InputError naming the file when it cannot be written.
void WriteExperimentFigure(const ExperimentSummary& summary, const std::filesystem::path& png);

}  // namespace kg
