<launch>
  <!-- BotLab Event 2 in the simulator: the built-in maze (six cones in the rainbow colours),
       the simulator with odometry and its camera (sim.launch mode:=none, no map -> odom of its
       own), mbot_vision's cone detector (its save_cones writes OUTPUT/cones.yaml) and the event2
       mission node, which explores with SLAM, saves the map and the cones, drives to a random
       start, localizes globally with MCL on the saved map, visits the cones in rainbow order
       and returns; it writes OUTPUT/report.json and the launch ends with it.

       roslaunch mbot_bringup event2_sim.launch rviz:=true output:=/tmp/event2

       Arguments:
         world        the world (maze)
         speedup      simulated s per wall s (2.0; the camera is rendered on the CPU)
         seed         the simulator's noise seed (0)
         start_seed   the random start's seed (1)
         output       map, cones.yaml, report.json (event2_output, relative to ROS_HOME: give an absolute path)
         rviz         rviz with rviz/event2.rviz (false)
         exit_when_done  the launch ends with the report (true) -->
  <arg name="world" default="maze"/>
  <arg name="speedup" default="2.0"/>
  <arg name="seed" default="0"/>
  <arg name="start_seed" default="1"/>
  <arg name="output" default="event2_output"/>
  <arg name="rviz" default="false"/>
  <arg name="exit_when_done" default="true"/>

  <include file="$(find mbot_bringup)/launch/sim.launch">
    <arg name="mode" value="none"/>
    <arg name="localization" value="mission"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="speedup" value="$(arg speedup)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="rviz_config" value="$(find mbot_bringup)/rviz/event2.rviz"/>
  </include>
  <include file="$(find mbot_vision)/launch/cone_detector.launch">
    <arg name="cones_file" value="$(arg output)/cones.yaml"/>
  </include>
  <node pkg="mbot_bringup" type="event2" name="event2" output="screen" required="$(arg exit_when_done)">
    <rosparam command="load" file="$(find mbot_bringup)/config/event2.yaml"/>
    <param name="output_dir" value="$(arg output)"/>
    <param name="start_seed" value="$(arg start_seed)"/>
    <param name="exit_when_done" value="$(arg exit_when_done)"/>
  </node>
</launch>
