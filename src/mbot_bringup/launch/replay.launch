<launch>
  <!-- Plays a bag with its clock through SLAM or localization (no simulator, no robot).
       roslaunch mbot_bringup replay.launch bag:=$PWD/bags/maze_turns.bag mode:=slam output:=/tmp/replay
       roslaunch mbot_bringup replay.launch bag:=B.bag mode:=localization map:=M.yaml initial_pose:=global
       A converted MBot LCM log (rosrun mbot_bringup lcm_to_bag IN.log OUT.bag) replays the same way.

       Arguments:
         bag           the bag (absolute path; required): `scan`, tf odom -> base_link (or `odom`),
                       ideally `ground_truth/odom` for the error
         mode          slam | localization (slam)
         map           localization: the map file (required there)
         initial_pose  localization: "x y theta" in the map frame or "global" ("0 0 0")
         rate          play speed, bag seconds per wall second (1.0)
         start         start this many seconds into the bag (0)
         delay         wall seconds between opening the bag and playing it, so that every node is
                       up and subscribed when its first message comes (5; a localization that
                       misses the start begins from the wrong pose)
         output        empty: just play (the launch ends with the bag); a directory: replay_report
                       writes map.yaml/.pgm, path.csv, path.png and report.json there (the
                       trajectory error against the bag's ground truth) and the launch ends with it
         align         the report's ground-truth alignment: start | none | empty = by mode (replay_report)
         exit_when_done  with output: end the launch once the report is written (true)
         description   also publish the robot model's tf (robot_state_publisher), for bags without
                       tf_static such as converted LCM logs (true)
         rviz          rviz with the mode's view (false)

       The bag's own map -> odom (a bag recorded with localization running) is dropped by
       mbot_common's tf_relay: the bag's /tf is played on /tf_bag. -->
  <arg name="bag"/>
  <arg name="mode" default="slam"/>
  <arg name="map" default=""/>
  <arg name="initial_pose" default="0 0 0"/>
  <arg name="rate" default="1.0"/>
  <arg name="start" default="0"/>
  <arg name="delay" default="5"/>
  <arg name="output" default=""/>
  <arg name="align" default=""/>
  <arg name="exit_when_done" default="true"/>
  <arg name="description" default="true"/>
  <arg name="rviz" default="false"/>

  <arg name="_mode_check" value="$(eval mode in ('slam', 'localization') or arg('mode_must_be_slam_or_localization'))"/>
  <arg name="_map_check" value="$(eval mode != 'localization' or map.strip() != '' or arg('map_is_required_in_mode_localization'))"/>
  <arg name="_report" value="$(eval output.strip() != '')"/>

  <param name="use_sim_time" value="true"/>
  <node pkg="rosbag" type="play" name="play" required="$(eval output.strip() == '')"
        args="--clock -d $(arg delay) -r $(arg rate) -s $(arg start) $(arg bag) /tf:=/tf_bag"/>
  <node pkg="mbot_common" type="tf_relay" name="tf_relay">
    <rosparam command="load" file="$(find mbot_common)/config/tf_relay.yaml"/>
  </node>
  <include if="$(arg description)" file="$(find mbot_bringup)/launch/description.launch"/>

  <include file="$(find mbot_bringup)/launch/stack.launch">
    <arg name="mode" value="$(arg mode)"/>
    <arg name="map" value="$(arg map)"/>
    <arg name="initial_pose" value="$(arg initial_pose)"/>
    <arg name="teleop" value="false"/>
  </include>

  <node if="$(arg _report)" pkg="mbot_bringup" type="replay_report" name="replay_report" output="screen"
        required="$(arg exit_when_done)">
    <rosparam command="load" file="$(find mbot_bringup)/config/replay_report.yaml"/>
    <param name="bag" value="$(arg bag)"/>
    <param name="output_dir" value="$(arg output)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="align" value="$(arg align)"/>
    <param name="exit_when_done" value="$(arg exit_when_done)"/>
  </node>

  <arg name="_view" value="$(eval 'mapping' if mode == 'slam' else 'localization')"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find mbot_bringup)/rviz/$(arg _view).rviz"/>
</launch>
