#pragma once
// The pipeline's notion of time: it commands the hardware, then asks the
// clock to advance one control period. In simulation the clock steps the
// physics (sim/episode); with real hardware it waits for the next
// period of the control loop.

namespace kg {

class ControlClock {
 public:
  virtual ~ControlClock() = default;
  // Seconds since an arbitrary origin (monotonic).
  virtual double Now() const = 0;
  // Lets `dt` seconds pass: the commands given so far act for that long.
  virtual void Advance(double dt) = 0;
};

}  // namespace kg
