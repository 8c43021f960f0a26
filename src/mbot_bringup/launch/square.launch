<launch>
  <!-- The stage-one demo: in the simulator, drive a 1 m square four times following `odom`
       (gyrodometry) while an encoder-only odometry runs beside it on the same data, then print
       both final errors against ground truth. The launch ends when the drive ends.
       roslaunch mbot_bringup square.launch rviz:=true speedup:=4 -->
  <arg name="world" default="empty"/>
  <arg name="rviz" default="true"/>
  <arg name="speedup" default="4.0"/>
  <arg name="seed" default="0"/>
  <arg name="laps" default="4"/>
  <arg name="side" default="1.0"/>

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
  <node pkg="mbot_bringup" type="drive_square" name="drive_square" output="screen" required="true">
    <rosparam command="load" file="$(find mbot_bringup)/config/drive_square.yaml"/>
    <param name="laps" value="$(arg laps)"/>
    <param name="side" value="$(arg side)"/>
    <param name="pose_topic" value="odom"/>
    <param name="linger" value="4.0"/>
    <rosparam param="compare_topics">[odom_encoders, odom]</rosparam>
  </node>
</launch>
