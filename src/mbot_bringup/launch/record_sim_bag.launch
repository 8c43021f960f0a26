<launch>
  <!-- Records a bag in the simulator (bz2-compressed unless bz2:=false), ending when the run ends.
       scripts/record_bag.sh wraps this for the bags of bags/README.md.

       drive:=waypoints (default): drives ~waypoints (`laps` times) by ground truth, turning in
       place at each corner, with map -> odom from ground truth (sim.launch
       localization:=ground_truth, mbot_bringup's ground_truth_localization).
       drive:=explore: explore_sim.launch (SLAM, planner, Pure Pursuit, frontier explorer; map ->
       odom from SLAM) until COMPLETE or FAILED; its report, final map and the world
       (world.yaml/.pgm, from ground_truth/map) go to `output`.

       Arguments:
         bag          output bag path (relative: to ~/.ros)
         topics       topics recorded (default: scan, tf, tf_static, odom, ground_truth/odom,
                      wheel_state, imu)
         world, seed, speedup, start_x, start_y, start_yaw, maze_seed, maze_cells: the simulator's
                      (sim.launch; empty = mbot_sim's sim.yaml)
         waypoints, laps, speed, turn_rate: the waypoint drive (drive_waypoints)
         camera_rate, camera_noise_sigma: the simulated camera's (empty = sim.yaml's 10 Hz and
                      2 grey levels); it renders only while camera/image_raw is recorded
         output, timeout: drive:=explore's report directory and run timeout [s, sim time]
         bz2          true: rosbag record compresses (bz2) as it records; false: uncompressed
                      (camera images at a speed-up arrive faster than bz2 compresses them: compress
                      afterwards with `rosbag compress -j`, as record_bag.sh does) -->
  <arg name="bag" default="mbot_sim.bag" doc="output bag path (relative: to ~/.ros)"/>
  <arg name="drive" default="waypoints" doc="waypoints | explore"/>
  <arg name="world" default="maze"/>
  <arg name="seed" default="1"/>
  <arg name="speedup" default="3.0"/>
  <arg name="speed" default="0.35"/>
  <arg name="turn_rate" default="2.5"/>
  <arg name="laps" default="1"/>
  <arg name="topics" default="/scan /tf /tf_static /odom /ground_truth/odom /wheel_state /imu" doc="topics recorded"/>
  <arg name="waypoints" default="[[0.0, -1.2], [1.2, -1.2], [1.2, -0.6], [1.8, -0.6], [1.8, 0.0], [1.2, 0.0], [1.2, 0.6], [0.0, 0.6], [0.0, 1.2], [1.8, 1.2], [1.8, 0.6], [2.4, 0.6], [2.4, 1.2], [2.4, -1.2]]"/>
  <arg name="start_x" default=""/>
  <arg name="start_y" default=""/>
  <arg name="start_yaw" default=""/>
  <arg name="maze_seed" default=""/>
  <arg name="maze_cells" default=""/>
  <arg name="camera_rate" default=""/>
  <arg name="camera_noise_sigma" default=""/>
  <arg name="output" default="exploration_output"/>
  <arg name="timeout" default="600.0"/>
  <arg name="bz2" default="true"/>

  <arg name="_drive_check" value="$(eval drive in ('waypoints', 'explore') or arg('drive_must_be_waypoints_or_explore'))"/>

  <group if="$(eval drive == 'waypoints')">
    <include file="$(find mbot_bringup)/launch/sim.launch">
      <arg name="mode" value="none"/>  <!-- this file brings its own stack -->
      <arg name="world" value="$(arg world)"/>
      <arg name="seed" value="$(arg seed)"/>
      <arg name="speedup" value="$(arg speedup)"/>
      <arg name="rviz" value="false"/>
      <arg name="localization" value="ground_truth"/>
      <arg name="start_x" value="$(arg start_x)"/>
      <arg name="start_y" value="$(arg start_y)"/>
      <arg name="start_yaw" value="$(arg start_yaw)"/>
      <arg name="maze_seed" value="$(arg maze_seed)"/>
      <arg name="maze_cells" value="$(arg maze_cells)"/>
    </include>
    <node pkg="mbot_bringup" type="drive_waypoints" name="drive" output="screen" required="true">
      <param name="pose_topic" value="ground_truth/odom"/>
      <param name="speed" value="$(arg speed)"/>
      <param name="turn_rate" value="$(arg turn_rate)"/>
      <param name="laps" value="$(arg laps)"/>
      <param name="linger" value="1.0"/>
      <rosparam param="waypoints" subst_value="true">$(arg waypoints)</rosparam>
    </node>
  </group>

  <include if="$(eval drive == 'explore')" file="$(find mbot_bringup)/launch/explore_sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="speedup" value="$(arg speedup)"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="timeout" value="$(arg timeout)"/>
    <arg name="start" value="$(eval ' '.join((start_x, start_y, start_yaw)) if str(start_x).strip() else '')"/>
    <arg name="maze_seed" value="$(arg maze_seed)"/>
    <arg name="maze_cells" value="$(arg maze_cells)"/>
  </include>

  <!-- After sim.yaml's values (loaded by sim_core.launch above): the later value wins. -->
  <param if="$(eval str(camera_rate).strip() != '')" name="mbot_sim/camera_rate" type="double" value="$(arg camera_rate)"/>
  <param if="$(eval str(camera_noise_sigma).strip() != '')" name="mbot_sim/camera_noise_sigma" type="double"
         value="$(arg camera_noise_sigma)"/>

  <arg name="_compression" value="$(eval '--bz2' if str(bz2).lower() in ('true', '1') else '')"/>
  <node pkg="rosbag" type="record" name="record"
        args="$(arg _compression) -O $(arg bag) $(arg topics)"/>
</launch>
