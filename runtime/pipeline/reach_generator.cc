#include "runtime/pipeline/reach_generator.h"

#include "runtime/common/error.h"
#include "runtime/pipeline/cds_reach_generator.h"
#include "runtime/pipeline/line_reach.h"

namespace kg {

const std::vector<std::string>& ReachGeneratorNames() {
  static const std::vector<std::string> kNames = {"cds", "line"};
  return kNames;
}

std::unique_ptr<ReachGenerator> MakeReachGenerator(const std::string& name) {
  if (name == "cds") return std::make_unique<CdsReachGenerator>();
  if (name == "line") return std::make_unique<LineReach>();
  std::string choices;
  for (const std::string& n : ReachGeneratorNames()) choices += (choices.empty() ? "" : ", ") + n;
  throw ArgumentError("unknown reach generator '" + name + "' (choose " + choices + ")");
}

}  // namespace kg
