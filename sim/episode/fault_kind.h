#pragma once
// The faults the simulated hardware can inject into an episode. The runtime
// never sees these names: it sees what real hardware would show (an empty
// frame, a frame without returns, a refused command status, a gripper width).
//
//   dropped_frame     the camera delivers no frame (an empty cloud) once
//   nan_frame         a frame with no returns at all (every pixel NaN) once
//   half_frame        a frame with half its rows missing (NaN) once
//   object_pushed     the object is pushed 3-5 cm across the table during the reach
//   closed_on_nothing the object is moved out from between the fingers as they close
//   lift_slip         the grip weakens during the lift: the object slides out
//   command_refused   the arm refuses joint commands for a while during the reach

#include <optional>
#include <string>
#include <vector>

namespace kg {

enum class FaultKind {
  kDroppedFrame,
  kNanFrame,
  kHalfFrame,
  kObjectPushed,
  kClosedOnNothing,
  kLiftSlip,
  kCommandRefused,
};

// "dropped_frame", "nan_frame", ...
const char* ToString(FaultKind kind);
// The kind named `name`, or nullopt.
std::optional<FaultKind> FaultKindFromString(const std::string& name);
// Every kind, in declaration order.
std::vector<FaultKind> AllFaultKinds();

}  // namespace kg
