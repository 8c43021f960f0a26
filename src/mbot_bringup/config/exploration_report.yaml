# Parameters of exploration_report (simulation only; private namespace). Every value is the default.
output_dir: exploration_output # where map, world, path.csv and report.json go (created; relative to the working directory)
run_timeout: 900.0             # no COMPLETE or FAILED this long after the start: FAILED "timeout" [s, sim time], > 0
sample_rate: 10.0              # path.csv rows per sim second [Hz], > 0
settle_time: 1.0               # waited after the end before the final pose is taken [s, sim time], >= 0
map_frame: map                 # frame of the SLAM map and the estimated pose
base_frame: base_link          # the robot frame
save_map_service: save_map   # std_srvs/Trigger saving the final map; empty or failing: the last `map` is written
save_path_param: slam_node/save_path   # parameter that service reads as its output path
start_service: explore/start   # called once ground truth and tf exist (empty: the explorer starts itself)
start_x: 0.0                   # the simulator's start pose in the world [m]
start_y: 0.0                   # [m]
start_yaw: 0.0                 # [rad]
coverage: true                 # run mbot_explore's explore_eval for `coverage`
robot_radius: 0.1              # robot radius for the coverage tool [m], > 0
exit_when_done: true           # exit after writing the report (required: ends the launch)
