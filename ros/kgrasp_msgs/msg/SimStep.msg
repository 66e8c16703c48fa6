# Lock-step simulation: asks the simulated hardware to let `duration` pass
# once it has taken the commands sent so far (the counts make the order of
# commands and steps independent of which topic arrives first).
float64 duration        # s of simulated time (> 0)
uint64 arm_commands     # arm commands the controller has sent so far
uint64 gripper_goals    # gripper goals the controller has sent so far
StageTiming[] stages    # pipeline states that ended since the last step, in order
