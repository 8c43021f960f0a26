<launch>
  <!-- UMBmark (Borenstein & Feng) in the simulator: `runs` clockwise and `runs` counter-clockwise
       squares of `side`, driven by drive_square's controller following an encoder-only odometry
       with the nominal values (odom_umbmark); each run's true end from ground_truth/odom; the
       fit's effective track and wheel radii are written to `output` with the motor keys of
       `calibration`. The launch ends when umbmark ends.
       roslaunch mbot_bringup umbmark.launch output:=/tmp/calibration_sim.yaml seed:=0 speedup:=4
       On the real robot measure the end errors by hand and use `rosrun mbot_bringup umbmark_fit`
       (README, "Odometry calibration (UMBmark)"). -->
  <arg name="output" default="$(env HOME)/.ros/mbot_calibration.yaml"/>
  <arg name="calibration" default="$(find mbot_firmware_bridge)/config/calibration_default.yaml"/>
  <arg name="rviz" default="false"/>
  <arg name="speedup" default="4.0"/>
  <arg name="seed" default="0"/>
  <arg name="runs" default="5"/>
  <arg name="side" default="1.0"/>
  <!-- The simulator's turn scrub (mbot_sim slip/turn_scrub, 4 % per rad/s) makes the effective
       track depend on the yaw rate: calibrate at the turn rate the robot drives with. 2.5 rad/s
       is mbot_planner's motion_controller max_angular (Pure Pursuit turns at its corners). -->
  <arg name="turn_rate" default="2.5"/>
  <arg name="linger" default="2.0"/>  <!-- umbmark keeps running this long after writing [s] -->

  <include file="$(find mbot_bringup)/launch/sim.launch">
    <arg name="mode" value="none"/>  <!-- this file brings its own stack -->
    <arg name="world" value="empty"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="speedup" value="$(arg speedup)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="calibration" value="$(arg calibration)"/>
    <!-- the middle of the empty world's 4 x 4 m arena (walls at -1.5 and 2.5): both squares and
         their end errors stay >= 0.8 m from the walls -->
    <arg name="start_x" value="0.5"/>
    <arg name="start_y" value="0.5"/>
  </include>
  <!-- The odometry the runs follow: encoders only, nominal (no calibration). -->
  <include file="$(find mbot_firmware_bridge)/launch/odometry.launch">
    <arg name="node_name" value="odometry_umbmark"/>
    <arg name="use_gyro" value="false"/>
    <arg name="odom_topic" value="odom_umbmark"/>
    <arg name="publish_tf" value="false"/>
    <arg name="publish_rate" value="50.0"/>
    <arg name="reset_service" value="reset_odometry_umbmark"/>
  </include>
  <node pkg="mbot_bringup" type="umbmark" name="umbmark" output="screen" required="true">
    <rosparam command="load" file="$(find mbot_bringup)/config/umbmark.yaml"/>
    <param name="runs" value="$(arg runs)"/>
    <param name="side" value="$(arg side)"/>
    <param name="turn_rate" value="$(arg turn_rate)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="calibration" value="$(arg calibration)"/>
    <param name="output" value="$(arg output)"/>
    <param name="linger" value="$(arg linger)"/>
  </node>
</launch>
