<launch>
  <!-- Odometry / gyrodometry from wheel_state (+ imu). Run twice side by side for a
       comparison, e.g. node_name:=odometry_encoders use_gyro:=false odom_topic:=odom_encoders
       publish_tf:=false reset_service:=reset_odometry_encoders.
       calibration: a calibration file (config/calibration_*.yaml) whose kinematic keys
       (wheel_radius [left, right], track; written by mbot_bringup's umbmark / umbmark_fit)
       replace odometry.yaml's nominal values; empty (default) = the nominal values.
       gyro_mode: threshold (gyrodometry) | always (the gyro's heading while it is healthy). -->
  <arg name="node_name" default="odometry"/>
  <arg name="use_gyro" default="true"/>
  <arg name="gyro_mode" default="threshold"/>
  <arg name="calibration" default=""/>
  <arg name="odom_topic" default="odom"/>
  <arg name="publish_tf" default="true"/>
  <arg name="publish_rate" default="0.0"/>  <!-- odom / tf at most this often [Hz]; 0: every step -->
  <arg name="reset_service" default="reset_odometry"/>
  <arg name="wheel_state_topic" default="wheel_state"/>
  <arg name="imu_topic" default="imu"/>

  <node pkg="mbot_firmware_bridge" type="odometry_node" name="$(arg node_name)" output="screen">
    <rosparam command="load" file="$(find mbot_firmware_bridge)/config/odometry.yaml"/>
    <param name="use_gyro" value="$(arg use_gyro)"/>
    <param name="gyro_mode" value="$(arg gyro_mode)"/>
    <rosparam if="$(eval calibration != '')" command="load" file="$(arg calibration)" ns="calibration"/>
    <param name="publish_tf" value="$(arg publish_tf)"/>
    <param name="publish_rate" type="double" value="$(arg publish_rate)"/>
    <remap from="odom" to="$(arg odom_topic)"/>
    <remap from="reset_odometry" to="$(arg reset_service)"/>
    <remap from="wheel_state" to="$(arg wheel_state_topic)"/>
    <remap from="imu" to="$(arg imu_topic)"/>
  </node>
</launch>
