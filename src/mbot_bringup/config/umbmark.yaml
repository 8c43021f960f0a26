# Parameters of umbmark (private namespace). Every value is the default.
side: 1.0                      # side L of the squares [m], > 0
runs: 5                        # runs per direction (clockwise first, alternating), >= 1
speed: 0.25                    # cruise speed [m/s], > 0
turn_rate: 1.5                 # maximum turn rate [rad/s], > 0
rate: 50.0                     # command rate [Hz], > 0
odom_topic: odom_umbmark       # the encoder-only odometry the runs follow (nav_msgs/Odometry)
ground_truth_topic: ground_truth/odom  # reference pose (nav_msgs/Odometry)
track: 0.1557                  # the followed odometry's track [m], > 0
wheel_radius: [0.04185, 0.04185]  # the followed odometry's [left, right] wheel radii [m], > 0
calibration: ""                # calibration file whose motor keys are copied into output ("" = none)
output: ""                     # calibration file written (motor keys of calibration + wheel_radius, track); required
start_delay: 0.5               # wait this long after the first poses before moving [s]
return_home: true             # before each run drive back to the first true pose (following ground truth)
settle: 1.0                    # wait this long after each run before taking its end pose [s]
run_time_limit: 120.0          # give up a run after this long [s, sim time]; nothing is written
seed: -1                       # the simulator's seed, stated in the written file (-1: not stated)
linger: 2.0                    # keep running this long before exiting [s]
