# One object seen on the table: a cluster and what the core's PPF detection
# made of it.
string object                  # model name, or "unknown" when no model matched
float64 score                  # detection score (the core's, 0 when unknown)
geometry_msgs/Pose pose        # X_WO: the object frame in header.frame_id of the array (metres)
geometry_msgs/Point[] cluster  # the cluster's points in the same frame (metres), decimated
