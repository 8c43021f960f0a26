# drive_path (scripts/drive_path): sends waypoints as one plan and reports the outcome on
# ~result (mbot_msgs/DriveResult). Every value is the code default (DRIVE_PATH_PARAMS).
# waypoints: [[x, y], ...]          # [m] instead of the square; unset: the square
side: 1.0                           # [m] side of the square, > 0
laps: 4                             # laps of the square (counter-clockwise unless clockwise), >= 1
x0: 0.0                             # [m] square start corner, x
y0: 0.0                             # [m] square start corner, y
clockwise: false                    # square direction
frame: map                          # frame of the plan
wait: true                          # wait for arrival and publish ~result
start_delay: 0.0                    # [s] wait this long (after /clock starts) before sending
timeout: 300.0                      # [s] give up waiting after this long
ground_truth_topic: ground_truth/odom  # for ~result (nav_msgs/Odometry)
linger: 2.0                         # [s] keep running after the result
corner_pause: 0.0                   # [s] > 0 (the square, with wait): each side its own plan, resting this long at every corner (stop, turn in place, drive straight; the odometry re-estimates the gyro bias); 0: one plan, corners rounded
