"""The private parameters of the bringup nodes: one table per node.

Each row is mbot_common.params.Param(name, default, type, unit, meaning): the parameter's name
is the key the node reads (`~name`), its default lives only here, and config/<node>.yaml states
the same defaults (test/test_params.py checks that, and that every name is a row of the
README's parameter tables). A default of None means "unset" (optional). The nodes read their
parameters with mbot_common.params.read_private_params(table, node_name).
"""
from mbot_common.params import Param, ParamError, check_type, read_params, read_private_params, unknown_params  # noqa: F401

DRIVE_PARAMS = (
    Param("waypoints", None, "list", "m",
          "`[[x, y], ...]` to drive instead of the square (each lap); unset: the square"),
    Param("final_heading", 0.0, "double", "rad", "heading to turn to after the last point"),
    Param("side", 1.0, "double", "m", "side of the square, > 0"),
    Param("laps", 4, "int", "", "laps of the square or of `waypoints`, >= 1; counter-clockwise unless `clockwise`"),
    Param("clockwise", False, "bool", "", "drive forward-right instead of forward-left"),
    Param("speed", 0.25, "double", "m/s", "cruise speed, > 0"),
    Param("turn_rate", 1.5, "double", "rad/s", "maximum turn rate, > 0"),
    Param("rate", 50.0, "double", "Hz", "command rate, > 0"),
    Param("pose_topic", "odom", "string", "", "the odometry the drive follows (nav_msgs/Odometry)"),
    Param("compare_topics", ["odom"], "string list", "", "odometries whose final error is reported"),
    Param("ground_truth_topic", "ground_truth/odom", "string", "", "reference pose (nav_msgs/Odometry)"),
    Param("timeout", 600.0, "double", "s", "give up after this long (sim time)"),
    Param("linger", 2.0, "double", "s", "keep the result latched this long before exiting"),
    Param("start_delay", 0.5, "double", "s", "wait this long after the first poses before moving (gyro bias at standstill)"),
)

UMBMARK_PARAMS = (
    Param("side", 1.0, "double", "m", "side L of the squares, > 0"),
    Param("runs", 5, "int", "", "runs per direction (clockwise first, alternating), >= 1"),
    Param("speed", 0.25, "double", "m/s", "cruise speed, > 0"),
    Param("turn_rate", 1.5, "double", "rad/s", "maximum turn rate, > 0"),
    Param("rate", 50.0, "double", "Hz", "command rate, > 0"),
    Param("odom_topic", "odom_umbmark", "string", "", "the encoder-only odometry the runs follow (nav_msgs/Odometry)"),
    Param("ground_truth_topic", "ground_truth/odom", "string", "", "reference pose (nav_msgs/Odometry)"),
    Param("track", 0.1557, "double", "m", "the followed odometry's track, > 0"),
    Param("wheel_radius", [0.04185, 0.04185], "list", "m", "the followed odometry's `[left, right]` wheel radii, > 0"),
    Param("calibration", "", "string", "", "calibration file whose motor keys are copied into `output` ('' = none)"),
    Param("output", "", "string", "", "calibration file written (motor keys of `calibration` + wheel_radius, track); required"),
    Param("start_delay", 0.5, "double", "s", "wait this long after the first poses before moving (gyro bias at standstill)"),
    Param("settle", 1.0, "double", "s", "wait this long after each run before taking its end pose"),
    Param("return_home", True, "bool", "", "before each run drive back to the first true pose (following ground truth), as a person puts the robot back on its start mark"),
    Param("run_time_limit", 120.0, "double", "s", "give up a run after this long (sim time); nothing is written"),
    Param("seed", -1, "int", "", "the simulator's seed, stated in the written file (-1: not stated)"),
    Param("linger", 2.0, "double", "s", "keep the result latched this long before exiting"),
)

GROUND_TRUTH_LOCALIZATION_PARAMS = (
    Param("map_frame", "map", "string", "", "parent of the published transform"),
    Param("odom_frame", "odom", "string", "", "child of the published transform"),
    Param("base_frame", "base_link", "string", "", "the robot frame odometry moves"),
)

STATIC_TF_PARAMS = (
    Param("transforms", [], "list", "m, rad",
          "list of `{parent, child, x, y, z, yaw}` (x, y, z, yaw default 0); must not be empty"),
)

EXPLORATION_REPORT_PARAMS = (
    Param("output_dir", "exploration_output", "string", "",
          "where map.yaml/.pgm, world.yaml/.pgm, path.csv and report.json go (created; relative to the node's working directory)"),
    Param("run_timeout", 900.0, "double", "s", "sim time after the start with no COMPLETE or FAILED: FAILED \"timeout\", > 0"),
    Param("sample_rate", 10.0, "double", "Hz", "path.csv rows per sim second, > 0"),
    Param("settle_time", 1.0, "double", "s", "sim time waited after the end before the final pose is taken, >= 0"),
    Param("map_frame", "map", "string", "", "frame of the SLAM map and the estimated pose"),
    Param("base_frame", "base_link", "string", "", "the robot frame"),
    Param("save_map_service", "save_map", "string", "",
          "std_srvs/Trigger that saves the final map; empty or failing: the last `map` message is written"),
    Param("save_path_param", "slam_node/save_path", "string", "",
          "the parameter that service reads as its output path (set to output_dir/map.yaml before the call)"),
    Param("start_service", "explore/start", "string", "",
          "std_srvs/Trigger called (retried every second) once ground truth and tf exist, so the run is recorded from its start; empty: the explorer starts itself"),
    Param("start_x", 0.0, "double", "m", "the simulator's start pose in the world (home, and world -> SLAM map frame)"),
    Param("start_y", 0.0, "double", "m", "the simulator's start pose in the world"),
    Param("start_yaw", 0.0, "double", "rad", "the simulator's start heading in the world"),
    Param("coverage", True, "bool", "", "run mbot_explore's explore_eval for `coverage` (null with a warning when it is missing)"),
    Param("robot_radius", 0.1, "double", "m", "robot radius given to the coverage tool, > 0"),
    Param("exit_when_done", True, "bool", "", "exit after writing the report (with `required`, this ends the launch)"),
)

TELEOP_PARAMS = (
    Param("linear_speed", 0.2, "double", "m/s", "forward speed of `w` (Shift: twice), > 0"),
    Param("angular_speed", 1.5, "double", "rad/s", "turn rate of `a` / `d` (Shift: twice), > 0"),
    Param("rate", 20.0, "double", "Hz", "command rate while a key is held, > 0"),
    Param("key_timeout", 0.6, "double", "s",
          "wall time a key keeps driving after its last event (longer than the terminal's key-repeat delay), > 0"),
)

REPLAY_REPORT_PARAMS = (
    Param("bag", "", "string", "", "the bag being played (its end time ends the replay; read with rosbag)"),
    Param("output_dir", "replay_output", "string", "",
          "where map.yaml/.pgm, path.csv, path.png and report.json go (created; relative to the node's working directory)"),
    Param("mode", "slam", "string", "", "`slam` or `localization`: what is being replayed"),
    Param("align", "", "string", "",
          "`start`: ground truth moved onto the first estimate (the SLAM map frame); `none`: used as it is (a map in the ground truth's frame); empty: `start` for slam, `none` for localization"),
    Param("ground_truth_topic", "ground_truth/odom", "string", "", "the bag's ground truth (nav_msgs/Odometry); missing: no error"),
    Param("map_frame", "map", "string", "", "frame of the map and the estimated pose"),
    Param("base_frame", "base_link", "string", "", "the robot frame"),
    Param("sample_rate", 10.0, "double", "Hz", "path.csv rows per second of bag time, > 0"),
    Param("stall_time", 5.0, "double", "s", "wall time without the clock advancing that also ends the replay, > 0"),
    Param("settle_time", 2.0, "double", "s", "wall time waited after the end before the map is saved, >= 0"),
    Param("save_map_service", "save_map", "string", "",
          "slam mode: std_srvs/Trigger that saves the final map; empty or failing: the last `map` message is written"),
    Param("save_path_param", "slam_node/save_path", "string", "",
          "the parameter that service reads as its output path (set to output_dir/map.yaml before the call)"),
    Param("exit_when_done", True, "bool", "", "exit after writing the report (with `required`, this ends the launch)"),
)

EVENT1_PARAMS = (
    Param("waypoints", [[1.5, 0.0], [1.5, 1.5], [0.0, 1.5], [-0.5, 0.5], [0.0, 0.0]], "list", "m",
          "the path `[[x, y], ...]` in the map frame (the start pose is the origin); the lap is origin -> waypoints -> origin (default: 6.3 m through mbot_sim's `convex` world, >= 0.38 m from every obstacle)"),
    Param("fast_laps", 2, "int", "", "laps driven fast on the saved map with MCL after the mapping lap, >= 0"),
    Param("mapping_speed", 0.25, "double", "m/s", "the controller's max_linear in the mapping lap, > 0"),
    Param("fast_speed", 0.6, "double", "m/s", "the controller's max_linear in the fast laps, > 0"),
    Param("fast_linear_accel", 1.0, "double", "m/s^2", "the controller's max_linear_accel in the fast laps, > 0"),
    Param("lap_timeout", 120.0, "double", "s", "a lap not finished after this long (sim time) ends the event FAILED, > 0"),
    Param("settle_time", 1.0, "double", "s", "sim time waited after each lap before its final error is taken, >= 0"),
    Param("slam_tf_timeout", 0.5, "double", "s", "slam_node's tf_timeout (as explore_stack.launch: a loaded machine at a speed-up)"),
    Param("slam_config", "", "string", "", "slam_node's parameters; empty: mbot_localization/config/slam_node.yaml"),
    Param("mcl_config", "", "string", "", "mcl_node's parameters; empty: mbot_localization/config/mcl_node.yaml"),
    Param("controller_config", "", "string", "",
          "motion_controller_node's parameters; empty: mbot_planner/config/motion_controller_node.yaml"),
    Param("output_dir", "event1_output", "string", "",
          "where map.yaml/.pgm, path.csv, path.png and report.json go (created; relative to the node's working directory)"),
    Param("ground_truth_topic", "ground_truth/odom", "string", "", "the simulator's ground truth (nav_msgs/Odometry); none on the robot: no errors"),
    Param("sample_rate", 10.0, "double", "Hz", "path.csv rows per sim second, > 0"),
    Param("exit_when_done", True, "bool", "", "exit after writing the report (with `required`, this ends the launch)"),
)

EVENT2_PARAMS = (
    Param("start_seed", 1, "int", "", "seed of the random start (same seed and map: same start)"),
    Param("standoff", 0.2, "double", "m", "the robot stops this far from a cone's centre, (0, 0.3)"),
    Param("safety_margin", 0.10, "double", "m", "planner and explorer safety margin (as explore_stack.launch)"),
    Param("explore_timeout", 600.0, "double", "s", "wall time for the exploration to end COMPLETE, > 0"),
    Param("localize_timeout", 120.0, "double", "s", "wall time for the global localization (wandering on the lidar), > 0"),
    Param("leg_timeout", 120.0, "double", "s", "sim time for each drive (to the start, a cone, back), > 0"),
    Param("slam_tf_timeout", 0.5, "double", "s", "slam_node's tf_timeout (as explore_stack.launch)"),
    Param("slam_config", "", "string", "", "slam_node's parameters; empty: mbot_localization/config/slam_node.yaml"),
    Param("mcl_config", "", "string", "", "mcl_node's parameters; empty: mbot_localization/config/mcl_node.yaml"),
    Param("planner_config", "", "string", "", "planner_node's parameters; empty: mbot_planner/config/planner_node.yaml"),
    Param("controller_config", "", "string", "",
          "motion_controller_node's parameters; empty: mbot_planner/config/motion_controller_node.yaml"),
    Param("explore_config", "", "string", "", "explore_node's parameters; empty: mbot_explore/config/explore_node.yaml"),
    Param("output_dir", "event2_output", "string", "",
          "where map.yaml/.pgm and report.json go (created; relative to the node's working directory)"),
    Param("ground_truth_topic", "ground_truth/odom", "string", "", "the simulator's ground truth (nav_msgs/Odometry); none on the robot: no errors"),
    Param("exit_when_done", True, "bool", "", "exit after writing the report (with `required`, this ends the launch)"),
)

# node -> table; config/<node>.yaml belongs to each (drive_waypoints is drive_square's node
# under another name and shares its table and config file).
ROBOT_CONTROL_PARAMS = (
    Param("stop_services", ["explore/stop", "cancel_goal"], "string list", "",
          "std_srvs/Trigger services `stop_robot` calls (relative names); one not advertised is skipped"),
    Param("stop_actions", ["forklift"], "string list", "",
          "actionlib servers whose every goal `stop_robot` cancels (an empty GoalID on `<name>/cancel`)"),
    Param("hold_time", 1.0, "double", "s", "`stop_robot` publishes zero `cmd_vel` this long, >= 0"),
    Param("hold_rate", 20.0, "double", "Hz", "rate of those zero commands, > 0"),
    Param("service_timeout", 1.0, "double", "s", "wait at most this long for each stop service, > 0"),
)

TABLES = {
    "drive_square": DRIVE_PARAMS,
    "umbmark": UMBMARK_PARAMS,
    "ground_truth_localization": GROUND_TRUTH_LOCALIZATION_PARAMS,
    "static_tf": STATIC_TF_PARAMS,
    "exploration_report": EXPLORATION_REPORT_PARAMS,
    "teleop_keyboard": TELEOP_PARAMS,
    "replay_report": REPLAY_REPORT_PARAMS,
    "event1": EVENT1_PARAMS,
    "event2": EVENT2_PARAMS,
    "robot_control": ROBOT_CONTROL_PARAMS,
}
