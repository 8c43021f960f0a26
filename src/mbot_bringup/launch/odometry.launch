<launch>
  <!-- Wheel odometry / gyrodometry from `wheel_state` and `imu`: the same node on the robot and
       in simulation. -->
  <arg name="use_gyro" default="true"/>        <!-- gyrodometry (true) or encoders only -->
  <arg name="odom_topic" default="odom"/>
  <arg name="publish_tf" default="true"/>      <!-- odom -> base_link -->
  <arg name="name" default="odometry"/>
  <node pkg="mbot_firmware_bridge" type="odometry_node" name="$(arg name)" output="screen">
    <rosparam command="load" file="$(find mbot_firmware_bridge)/config/odometry.yaml"/>
    <param name="use_gyro" value="$(arg use_gyro)"/>
    <param name="publish_tf" value="$(arg publish_tf)"/>
    <remap from="odom" to="$(arg odom_topic)"/>
  </node>
</launch>
