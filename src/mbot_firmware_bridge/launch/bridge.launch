<launch>
  <!-- The serial bridge to the MBot Classic's Pico firmware. -->
  <arg name="port" default="/dev/mbot_lcm"/>
  <arg name="control_mode" default="firmware"/>
  <arg name="calibration" default="$(find mbot_firmware_bridge)/config/calibration_robot.yaml"/>
  <!-- The odometry node also offers reset_odometry: the firmware's one is renamed here. -->
  <arg name="reset_odometry_service" default="reset_firmware_odometry"/>

  <node pkg="mbot_firmware_bridge" type="mbot_bridge_node" name="mbot_bridge" output="screen"
        respawn="true" respawn_delay="2">
    <rosparam command="load" file="$(find mbot_firmware_bridge)/config/bridge.yaml"/>
    <rosparam command="load" file="$(arg calibration)" ns="calibration"/>
    <param name="port" value="$(arg port)"/>
    <param name="control_mode" value="$(arg control_mode)"/>
    <remap from="reset_odometry" to="$(arg reset_odometry_service)"/>
  </node>
</launch>
