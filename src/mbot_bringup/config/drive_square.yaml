# Parameters of drive_square / drive_waypoints (private namespace). Every value is the default.
side: 1.0                      # side of the square [m], > 0
laps: 4                        # laps of the square or of ~waypoints, >= 1
clockwise: false               # drive forward-right instead of forward-left
speed: 0.25                    # cruise speed [m/s], > 0
turn_rate: 1.5                 # maximum turn rate [rad/s], > 0
rate: 50.0                     # command rate [Hz], > 0
pose_topic: odom               # the odometry the drive follows (nav_msgs/Odometry)
compare_topics: [odom]         # odometries whose final error is reported
ground_truth_topic: ground_truth/odom  # reference pose (nav_msgs/Odometry)
timeout: 600.0                 # give up after this long [s, sim time]
linger: 2.0                    # keep the result latched this long before exiting [s]
start_delay: 0.5               # wait this long after the first poses before moving (gyro bias at standstill) [s]
final_heading: 0.0             # heading to turn to after the last point [rad]
# waypoints: [[x, y], ...]     # unset by default: drive the square; set to drive these points [m]
