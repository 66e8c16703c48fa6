# How one grasping episode over ROS ended.
Header header
int32 episode                  # index of the episode in the run
bool success
string cause                   # "none" on success, else the core's failure cause
string detail                  # one line
string object                  # model of the target detection ("" when none)
float64 perception_ms          # core: segmentation + detection + selection, wall clock
float64 cloud_to_command_ms    # wall clock from the cloud's arrival to the first arm command
float64 ros_added_ms           # of it, ROS's part: receipt to frame, goals and command sent
StageTiming[] stages           # in the order visited
