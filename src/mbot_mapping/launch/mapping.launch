<launch>
  <!-- Occupancy-grid mapping from `scan` and a pose source.
       pose_source:=tf    map -> base_link from tf (localization, or ground truth in the sim)
       pose_source:=topic poses from a nav_msgs/Odometry topic (e.g. ground_truth/odom) -->
  <arg name="pose_source" default="tf"/>
  <arg name="pose_topic" default="ground_truth/odom"/>
  <arg name="config" default="$(find mbot_mapping)/config/mapping_node.yaml"/>
  <arg name="output" default="screen"/>
  <node pkg="mbot_mapping" type="mapping_node" name="mapping" output="$(arg output)">
    <rosparam command="load" file="$(arg config)"/>
    <param name="pose_source" value="$(arg pose_source)"/>
    <param name="pose_topic" value="$(arg pose_topic)"/>
  </node>
</launch>
