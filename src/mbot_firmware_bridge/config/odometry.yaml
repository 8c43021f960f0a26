# Parameters of odometry_node (private, ~name). Loaded by launch/odometry.launch.
# The kinematic calibration (~calibration/wheel_radius, ~calibration/track) comes from the
# robot's calibration file (odometry.launch calibration:=...), not from here.
# Robot geometry (MBot Classic)
wheel_radius: 0.04185        # wheel radius [m], default 0.04185, (0, 1)
track: 0.1557                # distance between the wheels [m], default 0.1557, (0, 10)
ticks_per_rev: 3744          # encoder counts per wheel revolution (48 x 78) [counts], default 3744, > 0
# Gyrodometry (Borenstein & Feng 1996)
use_gyro: true               # fuse the imu gyro; false = encoders only [bool], default true
gyro_mode: threshold         # threshold = gyrodometry (gyro_threshold); always = the gyro's heading on every step while the gyro is healthy [string], default threshold
gyro_timeout: 0.1            # a step without a new imu sample reuses the latest one if younger than this [s], default 0.1, >= 0
gyro_max_latency: 0.05       # a wheel_state waits at most this long (wall time) for the imu to cover its interval [s], default 0.05, 0..1
gyro_threshold: 0.125        # use the gyro's heading change when |gyro - encoder yaw rate| exceeds this [rad/s], default 0.125, >= 0
comparison_window: 0.05      # the two yaw rates are compared as means over this much recent time (0 = per step, as in the paper) [s], default 0.05, 0..1
# Gyro bias, estimated while standing still (both wheels' delta_ticks 0)
estimate_gyro_bias: true     # estimate the bias [bool], default true
initial_gyro_bias: 0.0       # bias before the first estimate [rad/s], default 0.0, [-1, 1]
bias_still_time: 0.5         # still for this long before samples count [s], default 0.5, >= 0
bias_max_rate: 0.1           # gyro samples above this are not bias samples [rad/s], default 0.1, > 0
bias_walk: 0.0002            # the bias's random walk, the Kalman filter's process noise [rad/s/sqrt(s)], default 0.0002, >= 0 (0: a constant bias)
bias_sample_noise: 0.003     # std dev of one step's gyro rate at standstill, the filter's measurement noise [rad/s], default 0.003, > 0
bias_min_samples: 100        # gyro_mode always: the gyro is healthy once the bias estimate has this many still samples [samples], default 100, >= 1
# Covariance growth
wheel_variance_per_meter: 0.0001  # variance of a wheel's distance per metre travelled [m^2/m], default 1e-4, >= 0
gyro_variance_rate: 0.00001       # variance of the gyro heading per second integrated [rad^2/s], default 1e-5, >= 0
# Input checks
max_wheel_speed: 60.0        # faster cumulative tick jumps are treated as an encoder reset [rad/s], default 60, > 0
# Output
publish_tf: true             # broadcast tf odom_frame -> base_frame [bool], default true
publish_rate: 0.0            # odom and tf at most this often, by message time (0 = every wheel_state step) [Hz], default 0, >= 0
odom_frame: odom             # frame_id of odom [string], default odom
base_frame: base_link        # child_frame_id of odom [string], default base_link
