<launch>
  <!-- BotLab Event 1 in the simulator: the `convex` world, the simulator with odometry
       (sim.launch mode:=none; no map -> odom of its own) and the event1 mission node, which
       starts SLAM and the controller for the mapping lap, then MCL on the saved map and a fast
       controller for the fast laps, and writes OUTPUT/report.json. The launch ends with it.

       roslaunch mbot_bringup event1_sim.launch rviz:=true output:=/tmp/event1

       Arguments:
         world        the world (convex); the waypoints must suit it
         speedup      simulated s per wall s (2.0)
         seed         the simulator's noise seed (0)
         output       map, path.csv, path.png, report.json (event1_output, relative to ROS_HOME:
                      give an absolute path)
         fast_laps    laps on the saved map with MCL (2)
         fast_speed   their speed limit [m/s] (0.6)
         rviz         rviz with rviz/event1.rviz (false)
         exit_when_done  the launch ends with the report (true) -->
  <arg name="world" default="convex"/>
  <arg name="speedup" default="2.0"/>
  <arg name="seed" default="0"/>
  <arg name="output" default="event1_output"/>
  <arg name="fast_laps" default="2"/>
  <arg name="fast_speed" default="0.6"/>
  <arg name="rviz" default="false"/>
  <arg name="exit_when_done" default="true"/>

  <include file="$(find mbot_bringup)/launch/sim.launch">
    <arg name="mode" value="none"/>
    <arg name="localization" value="mission"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="speedup" value="$(arg speedup)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="rviz_config" value="$(find mbot_bringup)/rviz/event1.rviz"/>
  </include>
  <node pkg="mbot_bringup" type="event1" name="event1" output="screen" required="$(arg exit_when_done)">
    <rosparam command="load" file="$(find mbot_bringup)/config/event1.yaml"/>
    <param name="output_dir" value="$(arg output)"/>
    <param name="fast_laps" value="$(arg fast_laps)"/>
    <param name="fast_speed" value="$(arg fast_speed)"/>
    <param name="exit_when_done" value="$(arg exit_when_done)"/>
  </node>
</launch>
