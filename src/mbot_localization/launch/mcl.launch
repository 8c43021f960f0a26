<launch>
  <!-- Monte Carlo localization against a map file or the `map` topic (map_file:=""). -->
  <arg name="map_file" default=""/>
  <arg name="map_topic" default="map"/>  <!-- the map topic read when map_file is empty -->
  <arg name="use_initial_pose" default="true"/>
  <arg name="initial_pose_x" default="0.0"/>
  <arg name="initial_pose_y" default="0.0"/>
  <arg name="initial_pose_a" default="0.0"/>
  <arg name="sensor_model" default="likelihood"/>
  <node pkg="mbot_localization" type="mcl_node" name="mcl_node" output="screen">
    <rosparam command="load" file="$(find mbot_localization)/config/mcl_node.yaml"/>
    <param name="map_file" value="$(arg map_file)"/>
    <param name="use_initial_pose" value="$(arg use_initial_pose)"/>
    <param name="initial_pose_x" value="$(arg initial_pose_x)"/>
    <param name="initial_pose_y" value="$(arg initial_pose_y)"/>
    <param name="initial_pose_a" value="$(arg initial_pose_a)"/>
    <param name="sensor_model" value="$(arg sensor_model)"/>
    <remap from="map" to="$(arg map_topic)"/>
  </node>
</launch>
