#include "runtime/pipeline/reach_generator.h"

#include "runtime/common/error.h"
#include "runtime/pipeline/cds_reach_generator.h"
#include "runtime/pipeline/line_reach.h"

namespace kg {

std::unique_ptr<ReachGenerator> MakeReachGenerator(const std::string& name) {
  if (name == "cds") return std::make_unique<CdsReachGenerator>();
  if (name == "line") return std::make_unique<LineReach>();
  throw ArgumentError("unknown reach generator '" + name + "' (choose cds or line)");
}

}  // namespace kg
