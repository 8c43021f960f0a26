<launch>
  <!-- On the MBot's Raspberry Pi: firmware bridge (serial to the Pico), robot model, odometry.
       The lidar driver (RPLidar A1 on /dev/rplidar) is not packaged by Debian: run one that
       publishes `scan` in frame `laser` (see the top-level README).
       roslaunch mbot_bringup robot.launch port:=/dev/mbot_lcm control_mode:=firmware -->
  <arg name="port" default="/dev/mbot_lcm"/>
  <arg name="control_mode" default="firmware"/>  <!-- firmware: VEL_CMD | host: our wheel PID -->
  <arg name="calibration" default="$(find mbot_firmware_bridge)/config/calibration_robot.yaml"/>
  <arg name="use_gyro" default="true"/>
  <arg name="rviz" default="false"/>

  <!-- The bridge's firmware-odometry reset is renamed reset_firmware_odometry: the odometry
       node owns reset_odometry. -->
  <include file="$(find mbot_firmware_bridge)/launch/bridge.launch">
    <arg name="port" value="$(arg port)"/>
    <arg name="control_mode" value="$(arg control_mode)"/>
    <arg name="calibration" value="$(arg calibration)"/>
  </include>
  <include file="$(find mbot_bringup)/launch/description.launch"/>
  <include file="$(find mbot_firmware_bridge)/launch/odometry.launch">
    <arg name="use_gyro" value="$(arg use_gyro)"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find mbot_bringup)/rviz/robot.rviz"/>
</launch>
