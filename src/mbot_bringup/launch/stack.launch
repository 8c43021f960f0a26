<launch>
  <!-- The software stack of one use of the robot, on whatever publishes `scan`, `odom` and tf
       odom -> base_link underneath (robot.launch: the MBot; sim.launch: the simulator). Both
       include this file with their `mode`; it is not meant to be launched alone.

       Arguments:
         mode          teleop | slam | localization | navigation | explore | none
                         teleop        nothing but the keyboard (map -> odom is the caller's)
                         slam          slam_node (full SLAM: `map`, tf map -> odom), drive it by keyboard
                         localization  mcl_node on `map` (map_server serves `map` from `map`),
                                       2D Pose Estimate in rviz sets `initialpose`
                         navigation    localization + planner_node + motion_controller_node:
                                       2D Nav Goal (`move_base_simple/goal`) plans and drives
                         explore       SLAM + planner + Pure Pursuit + explore_node (explore_stack.launch)
                         none          nothing (for launch files that bring their own stack)
         map           localization / navigation: a map_server .yaml or BotLab .map file; empty: a
                       `map` topic published by someone else is used (map_topic)
         map_topic     the map topic localization and the planner read when `map` is empty (map)
         initial_pose  localization / navigation: "x y theta" in the map frame [m, m, rad], or
                       "global" for global localization ("0 0 0")
         sensor_model  mcl_node's sensor model: likelihood | beam (likelihood; global needs likelihood)
         teleop        start teleop_keyboard (true in modes teleop, slam, localization)
         robot_control start robot_control (`stop_robot`: zero cmd_vel, every goal and action cancelled) (true)
         explore_config, autostart, safety_margin: explore_stack.launch's (explore mode) -->
  <arg name="mode" default="teleop"/>
  <arg name="map" default=""/>
  <arg name="map_topic" default="map"/>
  <arg name="initial_pose" default="0 0 0"/>
  <arg name="sensor_model" default="likelihood"/>
  <arg name="teleop" default="$(eval arg('mode') in ('teleop', 'slam', 'localization'))"/>
  <arg name="robot_control" default="true"/>
  <arg name="explore_config" default="$(find mbot_explore)/config/explore_node.yaml"/>
  <arg name="autostart" default="true"/>
  <arg name="safety_margin" default="0.10"/>

  <arg name="_localize" value="$(eval mode in ('localization', 'navigation'))"/>
  <arg name="_global" value="$(eval initial_pose.strip() == 'global')"/>
  <arg name="_pose" value="$(eval '0 0 0' if initial_pose.strip() == 'global' else initial_pose)"/>
  <!-- An unknown mode stops the launch here with "arg 'mode_must_be_teleop_slam_...' is not defined". -->
  <arg name="_mode_check" value="$(eval mode in ('teleop', 'slam', 'localization', 'navigation', 'explore', 'none') or
                                        arg('mode_must_be_teleop_slam_localization_navigation_explore_or_none'))"/>

  <include if="$(eval mode == 'slam')" file="$(find mbot_localization)/launch/slam.launch">
    <arg name="mode" value="full"/>
  </include>

  <group if="$(arg _localize)">
    <include if="$(eval map != '')" file="$(find mbot_mapping)/launch/map_server.launch">
      <arg name="map_file" value="$(arg map)"/>
    </include>
    <include file="$(find mbot_localization)/launch/mcl.launch">
      <arg name="map_topic" value="$(eval 'map' if map != '' else map_topic)"/>
      <arg name="use_initial_pose" value="$(eval str(_global).lower() != 'true')"/>
      <arg name="initial_pose_x" value="$(eval float(_pose.split()[0]))"/>
      <arg name="initial_pose_y" value="$(eval float(_pose.split()[1]))"/>
      <arg name="initial_pose_a" value="$(eval float(_pose.split()[2]))"/>
      <arg name="sensor_model" value="$(arg sensor_model)"/>
    </include>
  </group>

  <group if="$(eval mode == 'navigation')">
    <include file="$(find mbot_planner)/launch/planner.launch">
      <arg name="map_topic" value="$(eval 'map' if map != '' else map_topic)"/>
    </include>
    <param name="planner/safety_margin" type="double" value="$(arg safety_margin)"/>
  </group>

  <include if="$(eval mode == 'explore')" file="$(find mbot_bringup)/launch/explore_stack.launch">
    <arg name="explore_config" value="$(arg explore_config)"/>
    <arg name="autostart" value="$(arg autostart)"/>
    <arg name="safety_margin" value="$(arg safety_margin)"/>
  </include>

  <node if="$(arg robot_control)" pkg="mbot_bringup" type="robot_control" name="robot_control" output="screen">
    <rosparam command="load" file="$(find mbot_bringup)/config/robot_control.yaml"/>
  </node>

  <node if="$(arg teleop)" pkg="mbot_bringup" type="teleop_keyboard" name="teleop_keyboard" output="screen">
    <rosparam command="load" file="$(find mbot_bringup)/config/teleop_keyboard.yaml"/>
  </node>
</launch>
