# Parameters of replay_report (private, ~name): mbot_bringup.params REPLAY_REPORT_PARAMS.
# replay.launch sets bag, output_dir, mode and align from its arguments.
bag: ""                         # the bag being played (its end time ends the replay)
output_dir: replay_output       # map.yaml/.pgm, path.csv, path.png, report.json (relative to the node's working directory)
mode: slam                      # slam | localization
align: ""                       # start | none | empty = start for slam, none for localization
ground_truth_topic: ground_truth/odom  # the bag's ground truth (nav_msgs/Odometry); missing: no error
map_frame: map                  # frame of the map and the estimated pose
base_frame: base_link           # the robot frame
sample_rate: 10.0               # [Hz] path.csv rows per second of bag time, > 0
stall_time: 5.0                 # [s] wall time without the clock advancing that also ends the replay, > 0
settle_time: 2.0                # [s] wall time waited after the end before the map is saved, >= 0
save_map_service: save_map      # slam mode: std_srvs/Trigger saving the final map; empty/failing: the last `map` message
save_path_param: slam_node/save_path  # the parameter that service reads as its output path
exit_when_done: true            # exit after writing the report (required in replay.launch: ends the launch)
