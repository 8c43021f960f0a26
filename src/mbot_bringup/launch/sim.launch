<launch>
  <!-- The simulated MBot: simulator (virtual firmware, lidar, IMU, ground truth, /clock),
       robot model, odometry, and optionally rviz.
       roslaunch mbot_bringup sim.launch world:=maze rviz:=true speedup:=1 seed:=0
       World and start arguments passed to mbot_sim's sim_core.launch (empty = config/sim.yaml's
       value; meanings in mbot_sim's README): resolution, unknown_is_wall, maze_seed, maze_cells,
       maze_cells_y, maze_cell_size, maze_wall_thickness, maze_loops, maze_rooms, maze_start,
       maze_closed_rooms, maze_boxed_start, start_x, start_y, start_yaw. -->
  <arg name="world" default="maze"/>            <!-- empty | convex | maze | maze_gen | corridor_loop | large_floor | path/to/map.yaml -->
  <arg name="rviz" default="true"/>
  <arg name="speedup" default="1.0"/>           <!-- simulated s per wall s; 0 = as fast as possible -->
  <arg name="seed" default="0"/>
  <arg name="calibration" default="$(find mbot_firmware_bridge)/config/calibration_default.yaml"/>
  <arg name="use_gyro" default="true"/>         <!-- gyrodometry for `odom` -->
  <!-- none: map -> odom is the identity (the robot starts at the world origin, where odom
       starts); ground_truth: map -> odom from the simulator's ground truth, so map -> base_link
       is the true pose (for testing planning and control without localization). -->
  <arg name="localization" default="none"/>
  <arg name="rviz_config" default="$(find mbot_bringup)/rviz/sim.rviz"/>
  <!-- vision: true starts tag_detector_node and cone_detector_node (mbot_vision) on the
       simulated camera; tag_sizes: their per-id tag sizes. -->
  <arg name="vision" default="false"/>
  <arg name="cones" default="true"/>           <!-- with vision: also cone_detector_node -->
  <!-- forklift: true starts forklift_node (mbot_forklift's forklift.launch) on the simulator's lift;
       PLACE also needs planner_node and motion_controller_node. scene_file: an extra scene YAML
       (tags, cones, pallets, ...) added to the world's (mbot_sim's ~scene_file). -->
  <arg name="forklift" default="false"/>
  <arg name="scene_file" default=""/>
  <arg name="tag_sizes" default="$(find mbot_vision)/config/tag_sizes.yaml"/>
  <arg name="resolution" default=""/>
  <arg name="unknown_is_wall" default=""/>
  <arg name="maze_seed" default=""/>
  <arg name="maze_cells" default=""/>
  <arg name="maze_cells_y" default=""/>
  <arg name="maze_cell_size" default=""/>
  <arg name="maze_wall_thickness" default=""/>
  <arg name="maze_loops" default=""/>
  <arg name="maze_rooms" default=""/>
  <arg name="maze_start" default=""/>
  <arg name="maze_closed_rooms" default=""/>
  <arg name="maze_boxed_start" default=""/>
  <arg name="start_x" default=""/>
  <arg name="start_y" default=""/>
  <arg name="start_yaw" default=""/>

  <param name="use_sim_time" value="true"/>

  <include file="$(find mbot_sim)/launch/sim_core.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="speedup" value="$(arg speedup)"/>
    <arg name="calibration" value="$(arg calibration)"/>
    <arg name="resolution" value="$(arg resolution)"/>
    <arg name="unknown_is_wall" value="$(arg unknown_is_wall)"/>
    <arg name="maze_seed" value="$(arg maze_seed)"/>
    <arg name="maze_cells" value="$(arg maze_cells)"/>
    <arg name="maze_cells_y" value="$(arg maze_cells_y)"/>
    <arg name="maze_cell_size" value="$(arg maze_cell_size)"/>
    <arg name="maze_wall_thickness" value="$(arg maze_wall_thickness)"/>
    <arg name="maze_loops" value="$(arg maze_loops)"/>
    <arg name="maze_rooms" value="$(arg maze_rooms)"/>
    <arg name="maze_start" value="$(arg maze_start)"/>
    <arg name="maze_closed_rooms" value="$(arg maze_closed_rooms)"/>
    <arg name="maze_boxed_start" value="$(arg maze_boxed_start)"/>
    <arg name="start_x" value="$(arg start_x)"/>
    <arg name="start_y" value="$(arg start_y)"/>
    <arg name="start_yaw" value="$(arg start_yaw)"/>
    <arg name="scene_file" value="$(arg scene_file)"/>
  </include>
  <include file="$(find mbot_bringup)/launch/description.launch"/>
  <!-- odom and tf at 50 Hz (sim time): the virtual firmware steps at 220 Hz, which at a 5x
       speed-up sent 1100 tf messages per wall second to every listener. -->
  <include file="$(find mbot_firmware_bridge)/launch/odometry.launch">
    <arg name="use_gyro" value="$(arg use_gyro)"/>
    <arg name="publish_rate" value="50.0"/>
  </include>

  <node if="$(eval localization == 'none')" pkg="mbot_bringup" type="static_tf" name="map_odom_identity">
    <rosparam param="transforms">[{parent: map, child: odom, x: 0.0, y: 0.0, z: 0.0, yaw: 0.0}]</rosparam>
  </node>

  <node if="$(eval localization == 'ground_truth')" pkg="mbot_bringup" type="ground_truth_localization"
        name="ground_truth_localization">
    <rosparam command="load" file="$(find mbot_bringup)/config/ground_truth_localization.yaml"/>
  </node>

  <group if="$(arg vision)">
    <include file="$(find mbot_vision)/launch/tag_detector.launch">
      <arg name="tag_sizes" value="$(arg tag_sizes)"/>
    </include>
    <include if="$(arg cones)" file="$(find mbot_vision)/launch/cone_detector.launch"/>
  </group>
  <include if="$(arg forklift)" file="$(find mbot_forklift)/launch/forklift.launch"/>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
