# Outcome of a scripted drive (drive_square / drive_waypoints in mbot_bringup, drive_path in
# mbot_planner), on `~result` (latched) when the drive ends.
Header header
bool completed                  # the drive reached its last waypoint (drive_path: the follower reported ARRIVED)
float64 duration_s              # from the start of the drive to its end [s]
uint32 laps                     # laps driven (1 for a single path)
geometry_msgs/Point[] waypoints # the waypoints driven, in the drive's frame [m]
bool has_ground_truth           # the two fields below are set
geometry_msgs/Point ground_truth_final  # ground-truth position at the end [m]
float64 ground_truth_error_m    # distance from it to the last waypoint [m]
string[] odometry_topics        # odometries compared against ground truth (drive_square)
float64[] position_error_m      # their final position error after aligning the start poses [m], same order
float64[] heading_error_rad     # their final heading error, signed [rad], same order
