<launch>
  <!-- The stage-one demo: in the simulator, drive a 1 m square four times following `follow`
       (default `odom`, gyrodometry) while other odometries run beside it on the same data, then
       print every final error against ground truth side by side:
         odom_encoders             encoders only, nominal wheel_radius / track (odometry.yaml)
         odom_calibrated           encoders only, calibrated (`calibration`: UMBmark's
                                   wheel_radius / track; default mbot_firmware_bridge's
                                   calibration_sim.yaml, written by umbmark on the simulator)
         odom                      gyrodometry, gyro_mode threshold, nominal (sim.launch's)
         odom_gyro_always          gyro_mode always (the gyro's heading while healthy), nominal
         odom_gyro_calibrated      gyrodometry threshold with the calibration
       The launch ends when the drive ends.
       roslaunch mbot_bringup square.launch rviz:=true speedup:=4 -->
  <arg name="world" default="empty"/>
  <arg name="rviz" default="true"/>
  <arg name="speedup" default="4.0"/>
  <arg name="seed" default="0"/>
  <arg name="laps" default="4"/>
  <arg name="side" default="1.0"/>
  <arg name="follow" default="odom"/>
  <arg name="calibration" default="$(find mbot_firmware_bridge)/config/calibration_sim.yaml"/>

  <include file="$(find mbot_bringup)/launch/sim.launch">
    <arg name="mode" value="none"/>  <!-- this file brings its own stack -->
    <arg name="world" value="$(arg world)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="speedup" value="$(arg speedup)"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>
  <include file="$(find mbot_firmware_bridge)/launch/odometry.launch">
    <arg name="use_gyro" value="false"/>
    <arg name="odom_topic" value="odom_encoders"/>
    <arg name="publish_tf" value="false"/>
    <arg name="node_name" value="odometry_encoders"/>
    <arg name="reset_service" value="reset_odometry_encoders"/>
  </include>
  <include file="$(find mbot_firmware_bridge)/launch/odometry.launch">
    <arg name="use_gyro" value="false"/>
    <arg name="calibration" value="$(arg calibration)"/>
    <arg name="odom_topic" value="odom_calibrated"/>
    <arg name="publish_tf" value="false"/>
    <arg name="node_name" value="odometry_calibrated"/>
    <arg name="reset_service" value="reset_odometry_calibrated"/>
  </include>
  <include file="$(find mbot_firmware_bridge)/launch/odometry.launch">
    <arg name="gyro_mode" value="always"/>
    <arg name="odom_topic" value="odom_gyro_always"/>
    <arg name="publish_tf" value="false"/>
    <arg name="node_name" value="odometry_gyro_always"/>
    <arg name="reset_service" value="reset_odometry_gyro_always"/>
  </include>
  <include file="$(find mbot_firmware_bridge)/launch/odometry.launch">
    <arg name="calibration" value="$(arg calibration)"/>
    <arg name="odom_topic" value="odom_gyro_calibrated"/>
    <arg name="publish_tf" value="false"/>
    <arg name="node_name" value="odometry_gyro_calibrated"/>
    <arg name="reset_service" value="reset_odometry_gyro_calibrated"/>
  </include>
  <node pkg="mbot_bringup" type="drive_square" name="drive_square" output="screen" required="true">
    <rosparam command="load" file="$(find mbot_bringup)/config/drive_square.yaml"/>
    <param name="laps" value="$(arg laps)"/>
    <param name="side" value="$(arg side)"/>
    <param name="pose_topic" value="$(arg follow)"/>
    <param name="linger" value="4.0"/>
    <!-- standing still this long first: the gyro bias is estimated (gyro_mode always needs it) -->
    <param name="start_delay" value="3.0"/>
    <rosparam param="compare_topics">[odom_encoders, odom_calibrated, odom, odom_gyro_always, odom_gyro_calibrated]</rosparam>
  </node>
</launch>
