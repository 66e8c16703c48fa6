#include "sim/episode/fault_rates.h"

#include <cstdlib>
#include <sstream>

#include "runtime/common/error.h"

namespace kg {
namespace {

std::string KnownKinds() {
  std::string s = "all";
  for (const FaultKind k : AllFaultKinds()) s += std::string(", ") + kg::ToString(k);
  return s;
}

}  // namespace

std::string FaultRates::ToString() const {
  if (all) return "all";
  std::ostringstream s;
  for (size_t i = 0; i < rates.size(); ++i) {
    s << (i ? "," : "") << kg::ToString(rates[i].first) << ":" << rates[i].second;
  }
  return s.str();
}

FaultRates ParseFaultRates(const std::string& text) {
  FaultRates out;
  std::stringstream in(text);
  std::string item;
  int items = 0;
  while (std::getline(in, item, ',')) {
    ++items;
    const size_t colon = item.find(':');
    const std::string name = item.substr(0, colon);
    if (name == "all") {
      if (colon != std::string::npos)
        throw InputError("'all' takes no rate (one fault in every episode)");
      out.all = true;
      continue;
    }
    const std::optional<FaultKind> kind = FaultKindFromString(name);
    if (!kind) {
      throw InputError("unknown fault '" + name + "' (known: " + KnownKinds() + ")");
    }
    double rate = 1.0;
    if (colon != std::string::npos) {
      const std::string r = item.substr(colon + 1);
      char* end = nullptr;
      rate = std::strtod(r.c_str(), &end);
      if (r.empty() || *end != '\0' || !(rate >= 0.0 && rate <= 1.0)) {
        throw InputError("the rate of '" + name + "' must be a number in [0, 1], got '" + r + "'");
      }
    }
    for (const auto& [k, unused] : out.rates) {
      if (k == *kind) throw InputError("'" + name + "' is named twice");
    }
    out.rates.emplace_back(*kind, rate);
  }
  if (items == 0) throw InputError("empty list (known: " + KnownKinds() + ")");
  if (out.all && items > 1) throw InputError("'all' cannot be combined with other faults");
  return out;
}

std::vector<FaultKind> DrawFaults(const FaultRates& rates, std::mt19937& rng) {
  std::vector<FaultKind> out;
  if (rates.all) {
    const std::vector<FaultKind> kinds = AllFaultKinds();
    out.push_back(kinds[std::uniform_int_distribution<size_t>(0, kinds.size() - 1)(rng)]);
    return out;
  }
  for (const auto& [kind, rate] : rates.rates) {
    if (std::uniform_real_distribution<double>(0.0, 1.0)(rng) < rate) out.push_back(kind);
  }
  return out;
}

}  // namespace kg
