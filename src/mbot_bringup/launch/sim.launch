<launch>
  <!-- The simulated MBot: simulator (virtual firmware, lidar, IMU, camera, ground truth, /clock),
       robot model, odometry, and the stack of one use (`mode`, stack.launch), with its rviz view.
       roslaunch mbot_bringup sim.launch mode:=slam world:=maze speedup:=1 seed:=0
       roslaunch mbot_bringup sim.launch mode:=navigation       (the world's own map, start pose known)
       roslaunch mbot_bringup sim.launch mode:=localization map:=my_map.yaml initial_pose:=global
         mode          teleop | slam | localization | navigation | explore | none (teleop): stack.launch;
                       none = the simulator alone (for launch files that bring their own stack)
         map           localization / navigation: a map file; empty = the world's map (ground_truth/map)
         initial_pose  localization / navigation: "x y theta" or "global"; empty = the simulator's
                       start pose (start_x, start_y, start_yaw) when map is empty, else "0 0 0"
         teleop        teleop_keyboard (default: true in modes teleop, slam, localization)
         rviz_config   empty = the view of the mode (rviz/sim, mapping, localization, navigation,
                       explore; vision with vision:=true in teleop mode)
       World and start arguments passed to mbot_sim's sim_core.launch (empty = config/sim.yaml's
       value; meanings in mbot_sim's README): resolution, unknown_is_wall, maze_seed, maze_cells,
       maze_cells_y, maze_cell_size, maze_wall_thickness, maze_loops, maze_rooms, maze_start,
       maze_closed_rooms, maze_boxed_start, start_x, start_y, start_yaw. -->
  <arg name="mode" default="teleop"/>
  <arg name="map" default=""/>
  <arg name="initial_pose" default=""/>
  <arg name="teleop" default="$(eval arg('mode') in ('teleop', 'slam', 'localization'))"/>
  <arg name="world" default="maze"/>            <!-- empty | convex | maze | maze_gen | corridor_loop | large_floor | path/to/map.yaml -->
  <arg name="rviz" default="true"/>
  <arg name="speedup" default="1.0"/>           <!-- simulated s per wall s; 0 = as fast as possible -->
  <arg name="seed" default="0"/>
  <arg name="calibration" default="$(find mbot_firmware_bridge)/config/calibration_default.yaml"/>
  <arg name="use_gyro" default="true"/>         <!-- gyrodometry for `odom` -->
  <arg name="gyro_mode" default="threshold"/>   <!-- threshold | always (odometry_node's gyro_mode) -->
  <!-- odometry's kinematic calibration (UMBmark's wheel_radius, track): empty = nominal; e.g.
       $(find mbot_firmware_bridge)/config/calibration_sim.yaml, made by umbmark on this simulator.
       (`calibration` is the virtual firmware's motor calibration.) -->
  <arg name="odometry_calibration" default=""/>
  <!-- none: map -> odom is the identity (the robot starts at the world origin, where odom
       starts); ground_truth: map -> odom from the simulator's ground truth, so map -> base_link
       is the true pose (for testing planning and control without localization); any other
       value (stack: the default in modes slam, localization, navigation, explore): nothing, the
       localization of the stack (or of the including launch file) publishes it. -->
  <arg name="localization" default="$(eval 'none' if arg('mode') in ('teleop', 'none') else 'stack')"/>
  <arg name="rviz_config" default=""/>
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
    <arg name="gyro_mode" value="$(arg gyro_mode)"/>
    <arg name="calibration" value="$(arg odometry_calibration)"/>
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

  <include file="$(find mbot_bringup)/launch/stack.launch">
    <arg name="mode" value="$(arg mode)"/>
    <arg name="map" value="$(arg map)"/>
    <arg name="map_topic" value="ground_truth/map"/>
    <arg name="initial_pose" value="$(eval str(initial_pose) if str(initial_pose).strip() else
        ' '.join(str(v) if str(v).strip() else '0' for v in (start_x, start_y, start_yaw)) if not str(map).strip() else '0 0 0')"/>
    <arg name="teleop" value="$(arg teleop)"/>
  </include>

  <arg name="_view" value="$(eval {'slam': 'mapping', 'localization': 'localization', 'navigation': 'navigation',
                                   'explore': 'explore'}.get(mode, 'vision' if str(vision).lower() in ('true', '1') else 'sim'))"/>
  <arg name="_rviz_config" value="$(eval rviz_config if rviz_config.strip() else
                                         find('mbot_bringup') + '/rviz/' + _view + '.rviz')"/>
  <!-- localization / navigation on the world's map: the views' `map` display shows ground_truth/map. -->
  <arg name="_rviz_map" value="$(eval 'ground_truth/map' if mode in ('localization', 'navigation') and not str(map).strip() else 'map')"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg _rviz_config)">
    <remap from="map" to="$(arg _rviz_map)"/>
  </node>
</launch>
