<launch>
  <!-- BotLab Event 2 on the robot: robot.launch (mode none: bridge, lidar, camera, model,
       odometry), mbot_vision's cone detector on the camera (save_cones writes OUTPUT/cones.yaml)
       and the event2 mission node: exploration with SLAM while the cones are registered, then a
       random start, global localization on the saved map, the cones in rainbow order and back.
       Without ground truth the report has the times and the estimates, no true distances.

       roslaunch mbot_bringup event2.launch output:=$HOME/event2

       Arguments:
         output       map, cones.yaml, report.json (event2_output, relative to ROS_HOME: give an absolute path)
         start_seed   the random start's seed (1)
         camera_calibration  the camera's calibration (mbot_vision/config/camera_calibration.yaml)
         port, control_mode, calibration, lidar, rviz: as robot.launch (rviz: rviz/event2.rviz) -->
  <arg name="output" default="event2_output"/>
  <arg name="start_seed" default="1"/>
  <arg name="camera_calibration" default="$(find mbot_vision)/config/camera_calibration.yaml"/>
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
    <arg name="camera_calibration" value="$(arg camera_calibration)"/>
  </include>
  <include file="$(find mbot_vision)/launch/cone_detector.launch">
    <arg name="cones_file" value="$(arg output)/cones.yaml"/>
  </include>
  <node pkg="mbot_bringup" type="event2" name="event2" output="screen" required="true">
    <rosparam command="load" file="$(find mbot_bringup)/config/event2.yaml"/>
    <param name="output_dir" value="$(arg output)"/>
    <param name="start_seed" value="$(arg start_seed)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find mbot_bringup)/rviz/event2.rviz"/>
</launch>
