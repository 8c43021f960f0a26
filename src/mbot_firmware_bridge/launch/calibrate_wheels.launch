<launch>
  <!-- Wheel calibration against whatever drives motor_pwm_cmd (the bridge or the simulator).
       The starting calibration must be the one the receiver has loaded. -->
  <arg name="calibration" default="$(find mbot_firmware_bridge)/config/calibration_robot.yaml"/>
  <arg name="output" default="$(env HOME)/.ros/mbot_calibration.yaml"/>
  <arg name="runs" default="3"/>
  <node pkg="mbot_firmware_bridge" type="calibrate_wheels" name="calibrate_wheels" output="screen">
    <rosparam command="load" file="$(find mbot_firmware_bridge)/config/calibrate_wheels.yaml"/>
    <rosparam command="load" file="$(arg calibration)" ns="calibration"/>
    <param name="output" value="$(arg output)"/>
    <param name="runs" value="$(arg runs)"/>
  </node>
</launch>
