<launch>
  <!-- The exploration stack shared by explore_sim.launch and explore.launch (robot or
       simulator underneath): SLAM (slam_node, full mode, its shipped config; publishes `map`
       and tf map -> odom), planner_node + motion_controller_node (mbot_planner's
       planner.launch on `map`) and explore_node.

       Arguments:
         explore_config  explore_node's parameters (mbot_explore/config/explore_node.yaml)
         autostart       explore_node starts by itself once a map and the pose exist (true);
                         false: it waits for explore/start -->
  <arg name="explore_config" default="$(find mbot_explore)/config/explore_node.yaml"/>
  <arg name="autostart" default="true"/>

  <include file="$(find mbot_localization)/launch/slam.launch">
    <arg name="mode" value="full"/>
  </include>
  <include file="$(find mbot_planner)/launch/planner.launch">
    <arg name="map_topic" value="map"/>
  </include>
  <!-- mbot_explore has no launch file yet: the node with its shipped config. -->
  <node pkg="mbot_explore" type="explore_node" name="explore_node" output="screen">
    <rosparam command="load" file="$(arg explore_config)"/>
    <param name="autostart" value="$(arg autostart)"/>
  </node>
</launch>
