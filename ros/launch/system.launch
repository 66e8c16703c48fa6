<!-- The whole system against the simulated hardware: sim_hardware (the
     simulated Xtion, LWR 4 and WSG 50, in lock step), perception (detections
     and markers of every frame) and grasp_task (the episodes; the launch ends
     when it does). The episodes are those of
     kgrasp experiment on the same objects and seed. -->
<launch>
  <arg name="bundles" />
  <arg name="objects" default="[mug, wine_glass]" />
  <arg name="seed" default="1" />
  <arg name="episodes" default="20" />
  <arg name="reach" default="cds" />
  <arg name="perception" default="true" />

  <node pkg="kgrasp_ros" type="sim_hardware" name="sim_hardware" output="screen">
    <param name="bundles" value="$(arg bundles)" />
    <rosparam param="objects" subst_value="true">$(arg objects)</rosparam>
    <param name="seed" value="$(arg seed)" />
  </node>
  <node if="$(arg perception)" pkg="kgrasp_ros" type="perception" name="perception" output="log">
    <param name="bundles" value="$(arg bundles)" />
  </node>
  <node pkg="kgrasp_ros" type="grasp_task" name="grasp_task" output="screen" required="true">
    <param name="bundles" value="$(arg bundles)" />
    <param name="episodes" value="$(arg episodes)" />
    <param name="reach" value="$(arg reach)" />
  </node>
</launch>
