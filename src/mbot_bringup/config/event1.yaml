# Parameters of event1 (private, ~name): mbot_bringup.params EVENT1_PARAMS.
waypoints: [[1.5, 0.0], [1.5, 1.5], [0.0, 1.5], [-0.5, 0.5], [0.0, 0.0]]  # [m] the path in the map frame (start = origin); lap: origin -> waypoints -> origin
fast_laps: 2                 # laps driven fast on the saved map with MCL after the mapping lap, >= 0
mapping_speed: 0.25          # [m/s] controller max_linear in the mapping lap, > 0
fast_speed: 0.6              # [m/s] controller max_linear in the fast laps, > 0
fast_linear_accel: 1.0       # [m/s^2] controller max_linear_accel in the fast laps, > 0
lap_timeout: 120.0           # [s] a lap not finished after this long (sim time): FAILED, > 0
settle_time: 1.0             # [s] sim time waited after each lap before its final error is taken, >= 0
slam_tf_timeout: 0.5         # [s] slam_node's tf_timeout (as explore_stack.launch)
slam_config: ""              # slam_node's parameters; empty: mbot_localization/config/slam_node.yaml
mcl_config: ""               # mcl_node's parameters; empty: mbot_localization/config/mcl_node.yaml
controller_config: ""        # motion_controller_node's parameters; empty: mbot_planner/config/motion_controller_node.yaml
output_dir: event1_output    # map.yaml/.pgm, path.csv, path.png, report.json (relative to the node's working directory)
ground_truth_topic: ground_truth/odom  # the simulator's ground truth; none on the robot: no errors
sample_rate: 10.0            # [Hz] path.csv rows per sim second, > 0
exit_when_done: true         # exit after writing the report (required in the launch: ends it)
