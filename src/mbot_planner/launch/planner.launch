<launch>
  <!-- The planner (A* on the obstacle-distance grid) and the Pure Pursuit path follower.
       roslaunch mbot_planner planner.launch map_topic:=map
       In the simulator without SLAM: map_topic:=ground_truth/map (and sim.launch localization:=ground_truth). -->
  <arg name="map_topic" default="map"/>
  <arg name="planner_config" default="$(find mbot_planner)/config/planner_node.yaml"/>
  <arg name="controller_config" default="$(find mbot_planner)/config/motion_controller_node.yaml"/>

  <node pkg="mbot_planner" type="planner_node" name="planner" output="screen">
    <rosparam command="load" file="$(arg planner_config)"/>
    <remap from="map" to="$(arg map_topic)"/>
  </node>
  <node pkg="mbot_planner" type="motion_controller_node" name="motion_controller" output="screen">
    <rosparam command="load" file="$(arg controller_config)"/>
  </node>
</launch>
