# One state of an episode of the grasping state machine.
string state      # perceive, select, reach, verify, close, lift, hold, recover
float64 wall_ms   # wall-clock milliseconds spent in it
float64 clock_s   # control-clock seconds spent in it
bool failed       # the episode failed in this state
string detail     # one line: what happened
