<launch>
  <!-- SLAM: localization against the map being built (mode:=full), or mapping_only /
       localization_only (map_file:=...). -->
  <arg name="mode" default="full"/>
  <arg name="map_file" default=""/>
  <node pkg="mbot_localization" type="slam_node" name="slam_node" output="screen">
    <rosparam command="load" file="$(find mbot_localization)/config/slam_node.yaml"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="map_file" value="$(arg map_file)"/>
  </node>
</launch>
