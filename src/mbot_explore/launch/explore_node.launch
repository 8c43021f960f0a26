<launch>
  <!-- explore_node alone (planner_node with plan_path, motion_controller_node, a `map` and tf
       map -> base_link must run). roslaunch mbot_explore explore_node.launch save_map_to:=/tmp/map.yaml -->
  <arg name="config" default="$(find mbot_explore)/config/explore_node.yaml"/>
  <arg name="map_topic" default="map"/>
  <arg name="save_map_to" default=""/>
  <arg name="autostart" default="true"/>
  <arg name="output" default="screen"/>
  <node pkg="mbot_explore" type="explore_node" name="explore" output="$(arg output)">
    <rosparam command="load" file="$(arg config)"/>
    <param name="save_map_to" value="$(arg save_map_to)"/>
    <param name="autostart" value="$(arg autostart)"/>
    <remap from="map" to="$(arg map_topic)"/>
  </node>
</launch>
