<!-- perception alone on a recorded bag: the bag's point clouds on
     camera/depth/points through perception; detections on detections and
     markers on detection_markers (record them with
     `rosbag record /detections`). -->
<launch>
  <arg name="bundles" />
  <arg name="bag" />
  <arg name="rate" default="1.0" />

  <node pkg="kgrasp_ros" type="perception" name="perception" output="screen">
    <param name="bundles" value="$(arg bundles)" />
  </node>
  <node pkg="rosbag" type="play" name="play" args="--delay 2 --rate $(arg rate) $(arg bag)"
        required="true" />
</launch>
