<launch>
  <!-- The exploration stack shared by explore_sim.launch and explore.launch (robot or
       simulator underneath): SLAM (slam_node, full mode, its shipped config; publishes `map`
       and tf map -> odom), planner_node + motion_controller_node (mbot_planner's
       planner.launch on `map`) and explore_node.

       Arguments:
         explore_config  explore_node's parameters (mbot_explore/config/explore_node.yaml)
         planner_config, controller_config  mbot_planner's planner.launch configs (its shipped ones)
         slam_tf_timeout  slam_node's tf_timeout [s sim]: how long a scan waits for odometry (0.5;
                          its shipped 0.1 s is 25 ms of wall time at speed-up 4, and a loaded
                          machine then drops scans)
         safety_margin   planner_node's and explore_node's safety_margin [m] (0.10; see below)
         autostart       explore_node starts by itself once a map and the pose exist (true);
                         false: it waits for explore/start -->
  <arg name="explore_config" default="$(find mbot_explore)/config/explore_node.yaml"/>
  <arg name="autostart" default="true"/>
  <arg name="planner_config" default="$(find mbot_planner)/config/planner_node.yaml"/>
  <arg name="controller_config" default="$(find mbot_planner)/config/motion_controller_node.yaml"/>
  <arg name="slam_tf_timeout" default="0.5"/>
  <arg name="safety_margin" default="0.10"/>

  <include file="$(find mbot_localization)/launch/slam.launch">
    <arg name="mode" value="full"/>
  </include>
  <!-- Overrides the value slam.launch loads from slam_node.yaml (a later param wins). -->
  <param name="slam_node/tf_timeout" type="double" value="$(arg slam_tf_timeout)"/>
  <include file="$(find mbot_planner)/launch/planner.launch">
    <arg name="map_topic" value="map"/>
    <arg name="planner_config" value="$(arg planner_config)"/>
    <arg name="controller_config" value="$(arg controller_config)"/>
  </include>
  <include file="$(find mbot_explore)/launch/explore_node.launch">
    <arg name="config" value="$(arg explore_config)"/>
    <arg name="autostart" value="$(arg autostart)"/>
  </include>
  <!-- The shipped margin (0.02 m, tuned on the simulator's 0.01 m ground-truth map) lets Pure
       Pursuit touch door jambs on the 0.05 m SLAM map: planner and explorer get the same larger
       margin (set after their config files, so it wins), as mbot_explore's maze rostest does. -->
  <param name="planner/safety_margin" type="double" value="$(arg safety_margin)"/>
  <param name="explore/safety_margin" type="double" value="$(arg safety_margin)"/>
</launch>
