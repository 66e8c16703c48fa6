# The two fingers (Weiss WSG 50) as the gripper driver measures them.
Header header
float64 width       # m between the fingertip faces
float64 force       # N grip force now (magnitude)
bool holding        # stopped on an object at the force limit
float64 max_width   # m, largest opening
