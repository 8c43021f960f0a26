<launch>
  <!-- The simulated MBot: simulator (virtual firmware, lidar, IMU, ground truth, /clock),
       robot model, odometry, and optionally rviz.
       roslaunch mbot_bringup sim.launch world:=maze rviz:=true speedup:=1 seed:=0 -->
  <arg name="world" default="maze"/>            <!-- empty | convex | maze | path/to/map.yaml -->
  <arg name="rviz" default="true"/>
  <arg name="speedup" default="1.0"/>           <!-- simulated s per wall s; 0 = as fast as possible -->
  <arg name="seed" default="0"/>
  <arg name="calibration" default="$(find mbot_firmware_bridge)/config/calibration_default.yaml"/>
  <arg name="use_gyro" default="true"/>         <!-- gyrodometry for `odom` -->
  <!-- none: map -> odom is the identity (the robot starts at the world origin, where odom
       starts); ground_truth: map -> odom from the simulator's ground truth, so map -> base_link
       is the true pose (for testing planning and control without localization). -->
  <arg name="localization" default="none"/>
  <arg name="rviz_config" default="$(find mbot_bringup)/rviz/sim.rviz"/>

  <param name="use_sim_time" value="true"/>

  <include file="$(find mbot_sim)/launch/sim_core.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="speedup" value="$(arg speedup)"/>
    <arg name="calibration" value="$(arg calibration)"/>
  </include>
  <include file="$(find mbot_bringup)/launch/description.launch"/>
  <include file="$(find mbot_firmware_bridge)/launch/odometry.launch">
    <arg name="use_gyro" value="$(arg use_gyro)"/>
  </include>

  <node if="$(eval localization == 'none')" pkg="mbot_bringup" type="static_tf" name="map_odom_identity">
    <rosparam param="transforms">[{parent: map, child: odom, x: 0.0, y: 0.0, z: 0.0, yaw: 0.0}]</rosparam>
  </node>

  <node if="$(eval localization == 'ground_truth')" pkg="mbot_bringup" type="ground_truth_localization"
        name="ground_truth_localization">
    <rosparam command="load" file="$(find mbot_bringup)/config/ground_truth_localization.yaml"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
