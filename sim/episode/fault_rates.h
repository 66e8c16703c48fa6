#pragma once
// Which faults an experiment injects, and how often: `all` (one fault in
// every episode, its kind drawn per episode) or a list of kinds with a rate
// each (each drawn independently per episode), as `kgrasp experiment
// --faults` takes them:
//
//   all
//   dropped_frame:0.2,nan_frame:0.1,lift_slip     (a kind without a rate: 1)

#include <random>
#include <string>
#include <utility>
#include <vector>

#include "sim/episode/fault_kind.h"

namespace kg {

struct FaultRates {
  bool all = false;                                 // one fault per episode, kind uniform
  std::vector<std::pair<FaultKind, double>> rates;  // kind, probability per episode in [0, 1]

  bool empty() const { return !all && rates.empty(); }
  // "all", or the list in the form ParseFaultRates reads.
  std::string ToString() const;
};

// Parses `text` (see above). Throws kg::InputError naming the bad item and
// the known kinds for an unknown kind, a rate outside [0, 1], a kind named
// twice, `all` with other items, or an empty list.
FaultRates ParseFaultRates(const std::string& text);

// The faults of one episode, drawn with `rng` (empty when none).
std::vector<FaultKind> DrawFaults(const FaultRates& rates, std::mt19937& rng);

}  // namespace kg
