<launch>
  <!-- The main job on the robot: robot.launch in mode explore (firmware bridge, lidar, camera,
       model, odometry + SLAM + planner + Pure Pursuit + frontier exploration, explore_stack.launch).
       No report writer (that needs the simulator's ground truth).

       roslaunch mbot_bringup explore.launch port:=/dev/mbot_lcm rviz:=true

       Arguments:
         port           the Pico's serial port (/dev/mbot_lcm)
         control_mode   firmware: the firmware's wheel PID | host: ours (firmware)
         calibration    mbot_firmware_bridge/config/calibration_robot.yaml
         use_gyro       gyrodometry for `odom` (true)
         lidar          rplidar | none (rplidar; see robot.launch)
         rviz           rviz with rviz/explore.rviz (false)
         explore_config explore_node's parameters (mbot_explore/config/explore_node.yaml) -->
  <arg name="port" default="/dev/mbot_lcm"/>
  <arg name="control_mode" default="firmware"/>
  <arg name="calibration" default="$(find mbot_firmware_bridge)/config/calibration_robot.yaml"/>
  <arg name="use_gyro" default="true"/>
  <arg name="lidar" default="rplidar"/>
  <arg name="rviz" default="false"/>
  <arg name="explore_config" default="$(find mbot_explore)/config/explore_node.yaml"/>

  <include file="$(find mbot_bringup)/launch/robot.launch">
    <arg name="mode" value="explore"/>
    <arg name="port" value="$(arg port)"/>
    <arg name="control_mode" value="$(arg control_mode)"/>
    <arg name="calibration" value="$(arg calibration)"/>
    <arg name="use_gyro" value="$(arg use_gyro)"/>
    <arg name="lidar" value="$(arg lidar)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="explore_config" value="$(arg explore_config)"/>
  </include>
</launch>
