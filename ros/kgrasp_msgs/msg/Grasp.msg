# A grasp chosen on a detected object.
Header header                 # frame_id: the frame of the poses
string object                 # model name of the detection it was chosen on
geometry_msgs/Pose pose       # X_WG: grasp centre between the fingertips, z = approach, x = closing
geometry_msgs/Pose pre_grasp  # X_WG of the pre-grasp, backed off along the approach
float64 width                 # m, opening at the contacts
float64 score                 # grasp quality
float64 lift_height           # m the object is lifted after closing
