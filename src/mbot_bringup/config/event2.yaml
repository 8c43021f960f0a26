# Parameters of event2 (private, ~name): mbot_bringup.params EVENT2_PARAMS.
start_seed: 1                # seed of the random start (same seed and map: same start)
standoff: 0.2                # [m] the robot stops this far from a cone's centre, (0, 0.3)
safety_margin: 0.10          # [m] planner and explorer safety margin (as explore_stack.launch)
explore_timeout: 600.0       # [s] wall time for the exploration to end COMPLETE, > 0
localize_timeout: 120.0      # [s] wall time for the global localization (wandering on the lidar), > 0
leg_timeout: 120.0           # [s] sim time for each drive (to the start, a cone, back), > 0
slam_tf_timeout: 0.5         # [s] slam_node's tf_timeout (as explore_stack.launch)
slam_config: ""              # slam_node's parameters; empty: mbot_localization/config/slam_node.yaml
mcl_config: ""               # mcl_node's parameters; empty: mbot_localization/config/mcl_node.yaml
planner_config: ""           # planner_node's parameters; empty: mbot_planner/config/planner_node.yaml
controller_config: ""        # motion_controller_node's parameters; empty: mbot_planner/config/motion_controller_node.yaml
explore_config: ""           # explore_node's parameters; empty: mbot_explore/config/explore_node.yaml
output_dir: event2_output    # map.yaml/.pgm, report.json (relative to the node's working directory)
ground_truth_topic: ground_truth/odom  # the simulator's ground truth; none on the robot: no errors
exit_when_done: true         # exit after writing the report (required in the launch: ends it)
