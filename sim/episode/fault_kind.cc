#include "sim/episode/fault_kind.h"

namespace kg {

const char* ToString(FaultKind kind) {
  switch (kind) {
    case FaultKind::kDroppedFrame:
      return "dropped_frame";
    case FaultKind::kNanFrame:
      return "nan_frame";
    case FaultKind::kHalfFrame:
      return "half_frame";
    case FaultKind::kObjectPushed:
      return "object_pushed";
    case FaultKind::kClosedOnNothing:
      return "closed_on_nothing";
    case FaultKind::kLiftSlip:
      return "lift_slip";
    case FaultKind::kCommandRefused:
      return "command_refused";
  }
  return "?";
}

std::vector<FaultKind> AllFaultKinds() {
  return {FaultKind::kDroppedFrame,  FaultKind::kNanFrame,        FaultKind::kHalfFrame,
          FaultKind::kObjectPushed,  FaultKind::kClosedOnNothing, FaultKind::kLiftSlip,
          FaultKind::kCommandRefused};
}

std::optional<FaultKind> FaultKindFromString(const std::string& name) {
  for (const FaultKind k : AllFaultKinds()) {
    if (name == ToString(k)) return k;
  }
  return std::nullopt;
}

}  // namespace kg
