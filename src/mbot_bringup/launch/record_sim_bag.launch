<launch>
  <!-- Records a mapping bag in the simulator: drives ~waypoints by ground truth (turning in
       place at each corner), has mbot_bringup publish map -> odom from ground truth
       (localization:=ground_truth), and records scan, tf,
       tf_static, odom, ground_truth/odom, wheel_state and imu (bz2-compressed).
       scripts/record_bag.sh wraps this for the bags of bags/README.md. -->
  <arg name="bag" default="mbot_sim.bag" doc="output bag path (relative: to ~/.ros)"/>
  <arg name="world" default="maze"/>
  <arg name="seed" default="1"/>
  <arg name="speedup" default="3.0"/>
  <arg name="speed" default="0.35"/>
  <arg name="turn_rate" default="2.5"/>
  <arg name="topics" default="/scan /tf /tf_static /odom /ground_truth/odom /wheel_state /imu" doc="topics recorded"/>
  <arg name="waypoints" default="[[0.0, -1.2], [1.2, -1.2], [1.2, -0.6], [1.8, -0.6], [1.8, 0.0], [1.2, 0.0], [1.2, 0.6], [0.0, 0.6], [0.0, 1.2], [1.8, 1.2], [1.8, 0.6], [2.4, 0.6], [2.4, 1.2], [2.4, -1.2]]"/>

  <include file="$(find mbot_bringup)/launch/sim.launch">
    <arg name="mode" value="none"/>  <!-- this file brings its own stack -->
    <arg name="world" value="$(arg world)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="speedup" value="$(arg speedup)"/>
    <arg name="rviz" value="false"/>
    <arg name="localization" value="ground_truth"/>
  </include>
  <node pkg="rosbag" type="record" name="record"
        args="--bz2 -O $(arg bag) $(arg topics)"/>
  <node pkg="mbot_bringup" type="drive_waypoints" name="drive" output="screen" required="true">
    <param name="pose_topic" value="ground_truth/odom"/>
    <param name="speed" value="$(arg speed)"/>
    <param name="turn_rate" value="$(arg turn_rate)"/>
    <param name="laps" value="1"/>
    <param name="linger" value="1.0"/>
    <rosparam param="waypoints" subst_value="true">$(arg waypoints)</rosparam>
  </node>
</launch>
