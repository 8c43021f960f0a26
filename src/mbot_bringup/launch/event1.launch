<launch>
  <!-- BotLab Event 1 on the robot: robot.launch (mode none: bridge, lidar, camera, model,
       odometry) and the event1 mission node (SLAM mapping lap, then fast laps with MCL on the
       saved map). Put the robot at the path's origin facing +x. Without ground truth the report
       has the lap times and the estimate; measure the final error by hand.

       roslaunch mbot_bringup event1.launch output:=$HOME/event1 waypoints:="[[1.5, 0], [1.5, 1.5], [0, 0]]"

       Arguments:
         output       map, path.csv, report.json (event1_output, relative to ROS_HOME)
         waypoints    the course's path [[x, y], ...] [m] (config/event1.yaml's: the simulator's convex world)
         fast_laps    laps on the saved map with MCL (2)
         fast_speed   their speed limit [m/s] (0.6)
         port, control_mode, calibration, lidar, rviz: as robot.launch -->
  <arg name="output" default="event1_output"/>
  <arg name="waypoints" default=""/>
  <arg name="fast_laps" default="2"/>
  <arg name="fast_speed" default="0.6"/>
  <arg name="port" default="/dev/mbot_lcm"/>
  <arg name="control_mode" default="firmware"/>
  <arg name="calibration" default="$(find mbot_firmware_bridge)/config/calibration_robot.yaml"/>
  <arg name="lidar" default="rplidar"/>
  <arg name="rviz" default="false"/>

  <include file="$(find mbot_bringup)/launch/robot.launch">
    <arg name="mode" value="none"/>
    <arg name="port" value="$(arg port)"/>
    <arg name="control_mode" value="$(arg control_mode)"/>
    <arg name="calibration" value="$(arg calibration)"/>
    <arg name="lidar" value="$(arg lidar)"/>
  </include>
  <node pkg="mbot_bringup" type="event1" name="event1" output="screen" required="true">
    <rosparam command="load" file="$(find mbot_bringup)/config/event1.yaml"/>
    <rosparam if="$(eval waypoints.strip() != '')" param="waypoints" subst_value="true">$(arg waypoints)</rosparam>
    <param name="output_dir" value="$(arg output)"/>
    <param name="fast_laps" value="$(arg fast_laps)"/>
    <param name="fast_speed" value="$(arg fast_speed)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find mbot_bringup)/rviz/event1.rviz"/>
</launch>
