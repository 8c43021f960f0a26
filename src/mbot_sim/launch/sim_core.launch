<launch>
  <!-- The simulated MBot alone (mbot_bringup's sim.launch includes this). Run with use_sim_time:
       the node publishes /clock.

       roslaunch mbot_sim sim_core.launch world:=maze_gen maze_seed:=3 maze_cells:=6

       World arguments (empty = the value of config/sim.yaml, where every default lives; see the
       README's parameter table):
         world                empty | convex | maze | maze_gen | corridor_loop | large_floor | path of a map_server YAML
         resolution           built-in world grid resolution [m], 0.005..0.1
         unknown_is_wall      true | false: a map YAML's unknown cells are walls
         maze_seed            maze_gen: seed of the maze (same arguments = same maze)
         maze_cells           maze_gen: N for an N x N maze, 2..20
         maze_cells_y         maze_gen: cells along y (0 = maze_cells)
         maze_cell_size       maze_gen: cell pitch [m], 0.3..2.0
         maze_wall_thickness  maze_gen: [m]
         maze_loops           maze_gen: fraction of the remaining inner walls removed, 0..1
         maze_rooms           maze_gen: number of open 2 x 2-cell rooms
         maze_start           maze_gen: corner | middle
         maze_closed_rooms    maze_gen: number of walled-off (unreachable) cells
         maze_boxed_start     maze_gen: true = the start cell walled on all four sides
       Start pose (empty = sim.yaml's, the world origin facing +x):
         start_x, start_y     [m] in map
         start_yaw            [rad]
       Objects added to the world's scene (tags, cones, wall_patches, floor_marks, pallets):
         scene_file           path of a scene YAML (empty: none) -->
  <arg name="world" default="maze" doc="empty | convex | maze | maze_gen | corridor_loop | large_floor | path of a map_server YAML"/>
  <arg name="seed" default="1"/>
  <arg name="speedup" default="1.0" doc="simulated s per wall s; 0 = as fast as possible"/>
  <arg name="calibration" default="$(find mbot_firmware_bridge)/config/calibration_default.yaml"
       doc="what the virtual firmware believes about the motors"/>
  <arg name="config" default="$(find mbot_sim)/config/sim.yaml"/>
  <arg name="output" default="screen"/>
  <arg name="resolution" default="" doc="built-in world resolution [m] (empty: sim.yaml)"/>
  <arg name="unknown_is_wall" default="" doc="true | false (empty: sim.yaml)"/>
  <arg name="maze_seed" default="" doc="maze_gen seed (empty: sim.yaml)"/>
  <arg name="maze_cells" default="" doc="maze_gen N x N cells (empty: sim.yaml)"/>
  <arg name="maze_cells_y" default="" doc="maze_gen cells along y, 0 = maze_cells (empty: sim.yaml)"/>
  <arg name="maze_cell_size" default="" doc="maze_gen cell pitch [m] (empty: sim.yaml)"/>
  <arg name="maze_wall_thickness" default="" doc="maze_gen wall thickness [m] (empty: sim.yaml)"/>
  <arg name="maze_loops" default="" doc="maze_gen fraction of inner walls removed (empty: sim.yaml)"/>
  <arg name="maze_rooms" default="" doc="maze_gen open 2 x 2 rooms (empty: sim.yaml)"/>
  <arg name="maze_start" default="" doc="maze_gen corner | middle (empty: sim.yaml)"/>
  <arg name="maze_closed_rooms" default="" doc="maze_gen walled-off cells (empty: sim.yaml)"/>
  <arg name="maze_boxed_start" default="" doc="maze_gen boxed-in start, true | false (empty: sim.yaml)"/>
  <arg name="start_x" default="" doc="start x in map [m] (empty: sim.yaml)"/>
  <arg name="start_y" default="" doc="start y in map [m] (empty: sim.yaml)"/>
  <arg name="start_yaw" default="" doc="start heading [rad] (empty: sim.yaml)"/>
  <arg name="scene_file" default="" doc="extra scene YAML (pallets, tags, ...) added to the world's (empty: none)"/>

  <param name="/use_sim_time" value="true"/>
  <node pkg="mbot_sim" type="mbot_sim_node" name="mbot_sim" output="$(arg output)" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <rosparam command="load" file="$(arg calibration)" ns="calibration"/>
    <param name="world" value="$(arg world)"/>
    <param name="seed" type="int" value="$(arg seed)"/>
    <param name="speedup" type="double" value="$(arg speedup)"/>
    <param if="$(eval resolution != '')" name="resolution" type="double" value="$(arg resolution)"/>
    <param if="$(eval unknown_is_wall != '')" name="unknown_is_wall" type="bool" value="$(arg unknown_is_wall)"/>
    <param if="$(eval maze_seed != '')" name="maze_seed" type="int" value="$(arg maze_seed)"/>
    <param if="$(eval maze_cells != '')" name="maze_cells" type="int" value="$(arg maze_cells)"/>
    <param if="$(eval maze_cells_y != '')" name="maze_cells_y" type="int" value="$(arg maze_cells_y)"/>
    <param if="$(eval maze_cell_size != '')" name="maze_cell_size" type="double" value="$(arg maze_cell_size)"/>
    <param if="$(eval maze_wall_thickness != '')" name="maze_wall_thickness" type="double" value="$(arg maze_wall_thickness)"/>
    <param if="$(eval maze_loops != '')" name="maze_loops" type="double" value="$(arg maze_loops)"/>
    <param if="$(eval maze_rooms != '')" name="maze_rooms" type="int" value="$(arg maze_rooms)"/>
    <param if="$(eval maze_start != '')" name="maze_start" type="str" value="$(arg maze_start)"/>
    <param if="$(eval maze_closed_rooms != '')" name="maze_closed_rooms" type="int" value="$(arg maze_closed_rooms)"/>
    <param if="$(eval maze_boxed_start != '')" name="maze_boxed_start" type="bool" value="$(arg maze_boxed_start)"/>
    <param if="$(eval start_x != '')" name="start_x" type="double" value="$(arg start_x)"/>
    <param if="$(eval start_y != '')" name="start_y" type="double" value="$(arg start_y)"/>
    <param if="$(eval start_yaw != '')" name="start_yaw" type="double" value="$(arg start_yaw)"/>
    <param if="$(eval scene_file != '')" name="scene_file" type="str" value="$(arg scene_file)"/>
  </node>
</launch>
