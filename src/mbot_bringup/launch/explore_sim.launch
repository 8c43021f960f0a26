<launch>
  <!-- The main job in the simulator: explore an unknown world with SLAM, the planner, Pure
       Pursuit and the frontier explorer, come back home, and write a report. Ends by itself
       when exploration reports COMPLETE or FAILED (the report writer is required).

       roslaunch mbot_bringup explore_sim.launch world:=maze speedup:=4 seed:=0 output:=DIR rviz:=false

       Arguments:
         world      built-in world (empty | convex | maze | maze_gen | corridor_loop | large_floor) or a map_server YAML (maze)
         speedup    simulated s per wall s (4; 1 = real time; tested up to 5)
         seed       the simulator's noise seed (0)
         output     directory of map.yaml/.pgm, world.yaml/.pgm, path.csv, report.json
                    (exploration_output, relative to ROS_HOME / the working directory: give an absolute path)
         rviz       true: rviz with rviz/explore.rviz (false)
         start      "x y theta" start pose in the world [m, m, rad]; empty: the world origin facing +x
         timeout    sim seconds without COMPLETE or FAILED: the report says FAILED "timeout" (900)
         exit_when_done  true: the launch ends with the report (false: the report writer stays up)
         rviz_config    rviz configuration (rviz/explore.rviz)
         explore_config explore_node's parameters (mbot_explore/config/explore_node.yaml)
         planner_config, controller_config, slam_tf_timeout, safety_margin: see explore_stack.launch
         resolution, unknown_is_wall, maze_seed, maze_cells, maze_cells_y, maze_cell_size,
         maze_wall_thickness, maze_loops, maze_rooms, maze_start, maze_closed_rooms,
         maze_boxed_start: the world arguments of mbot_sim's sim_core.launch (empty = sim.yaml's) -->
  <arg name="world" default="maze"/>
  <arg name="speedup" default="4.0"/>
  <arg name="seed" default="0"/>
  <arg name="output" default="exploration_output"/>
  <arg name="rviz" default="false"/>
  <arg name="start" default=""/>
  <arg name="timeout" default="900.0"/>
  <arg name="exit_when_done" default="true"/>
  <arg name="rviz_config" default="$(find mbot_bringup)/rviz/explore.rviz"/>
  <arg name="explore_config" default="$(find mbot_explore)/config/explore_node.yaml"/>
  <arg name="planner_config" default="$(find mbot_planner)/config/planner_node.yaml"/>
  <arg name="controller_config" default="$(find mbot_planner)/config/motion_controller_node.yaml"/>
  <arg name="slam_tf_timeout" default="0.5"/>
  <arg name="safety_margin" default="0.10"/>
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

  <!-- Simulator, robot model, odometry; map -> odom comes from SLAM. -->
  <include file="$(find mbot_bringup)/launch/sim.launch">
    <arg name="mode" value="none"/>  <!-- this file brings its own stack -->
    <arg name="world" value="$(arg world)"/>
    <arg name="speedup" value="$(arg speedup)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="rviz_config" value="$(arg rviz_config)"/>
    <arg name="localization" value="slam"/>
    <arg name="start_x" value="$(eval start.split()[0] if start.strip() else '')"/>
    <arg name="start_y" value="$(eval start.split()[1] if start.strip() else '')"/>
    <arg name="start_yaw" value="$(eval start.split()[2] if start.strip() else '')"/>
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
  </include>

  <!-- The report writer starts the explorer (explore/start) once it sees the robot. -->
  <include file="$(find mbot_bringup)/launch/explore_stack.launch">
    <arg name="explore_config" value="$(arg explore_config)"/>
    <arg name="autostart" value="false"/>
    <arg name="planner_config" value="$(arg planner_config)"/>
    <arg name="controller_config" value="$(arg controller_config)"/>
    <arg name="slam_tf_timeout" value="$(arg slam_tf_timeout)"/>
    <arg name="safety_margin" value="$(arg safety_margin)"/>
  </include>

  <node pkg="mbot_bringup" type="exploration_report" name="exploration_report" output="screen"
        required="$(arg exit_when_done)">
    <rosparam command="load" file="$(find mbot_bringup)/config/exploration_report.yaml"/>
    <param name="output_dir" value="$(arg output)"/>
    <param name="run_timeout" value="$(arg timeout)"/>
    <param name="exit_when_done" value="$(arg exit_when_done)"/>
    <param name="start_x" value="$(eval float(start.split()[0]) if start.strip() else 0.0)"/>
    <param name="start_y" value="$(eval float(start.split()[1]) if start.strip() else 0.0)"/>
    <param name="start_yaw" value="$(eval float(start.split()[2]) if start.strip() else 0.0)"/>
  </node>
</launch>
