#include "runtime/pipeline/episode_result.h"

namespace kg {

const char* ToString(EpisodeState state) {
  switch (state) {
    case EpisodeState::kPerceive:
      return "perceive";
    case EpisodeState::kSelect:
      return "select";
    case EpisodeState::kReach:
      return "reach";
    case EpisodeState::kClose:
      return "close";
    case EpisodeState::kLift:
      return "lift";
    case EpisodeState::kHold:
      return "hold";
    case EpisodeState::kVerify:
      return "verify";
    case EpisodeState::kRecover:
      return "recover";
    case EpisodeState::kSucceeded:
      return "succeeded";
    case EpisodeState::kFailed:
      return "failed";
  }
  return "?";
}

const char* ToString(FailureCause cause) {
  switch (cause) {
    case FailureCause::kNone:
      return "none";
    case FailureCause::kNoCluster:
      return "no cluster";
    case FailureCause::kNoDetection:
      return "no detection";
    case FailureCause::kWrongDetection:
      return "wrong detection";
    case FailureCause::kNoReachableGrasp:
      return "no reachable grasp";
    case FailureCause::kIkFailure:
      return "IK failure";
    case FailureCause::kCollisionBeforeClosing:
      return "collision before closing";
    case FailureCause::kSlip:
      return "slip";
    case FailureCause::kSensorFailure:
      return "no usable frame";
    case FailureCause::kArmRefused:
      return "arm refused commands";
    case FailureCause::kSafetyStop:
      return "safety stop";
  }
  return "?";
}

std::vector<FailureCause> AllFailureCauses() {
  return {FailureCause::kNoCluster,      FailureCause::kNoDetection,
          FailureCause::kWrongDetection, FailureCause::kNoReachableGrasp,
          FailureCause::kIkFailure,      FailureCause::kCollisionBeforeClosing,
          FailureCause::kSlip,           FailureCause::kSensorFailure,
          FailureCause::kArmRefused,     FailureCause::kSafetyStop};
}

const StageRecord* EpisodeResult::Stage(EpisodeState state) const {
  for (const StageRecord& s : stages) {
    if (s.state == state) return &s;
  }
  return nullptr;
}

double EpisodeResult::ClockSeconds(EpisodeState state) const {
  double t = 0.0;
  for (const StageRecord& s : stages) {
    if (s.state == state) t += s.clock_s;
  }
  return t;
}

}  // namespace kg
