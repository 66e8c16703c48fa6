# Every cluster above the table of one point cloud, with the table plane.
Header header                 # stamp of the cloud; frame_id: the frame of poses and points
bool table_found              # false: no dominant plane, no detections
float64[4] table_plane        # a, b, c, d of a x + b y + c z + d = 0, (a, b, c) the up normal
float64 segmentation_ms       # core time, wall clock
float64 detection_ms          # core time, wall clock
Detection[] detections
