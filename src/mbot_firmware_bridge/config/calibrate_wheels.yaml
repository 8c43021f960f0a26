# Parameters of calibrate_wheels (private, ~name). The starting calibration is loaded into
# ~calibration (the one the bridge/simulator uses); the tool multiplies its polarities by the
# corrections it finds.
runs: 3                  # repeated sweeps; the table shows mean and variance over them [runs], default 3, [1, 100]
step_duration: 0.5       # time per duty step; speed measured over its second half [s], default 0.5, >= 0.1
duty_step: 0.05          # sweep increment [duty], default 0.05, (0, 0.5]
max_duty: 1.0            # sweep end [duty], default 1.0, (0, 1]
polarity_duty: 0.4       # forward duty of the one-wheel polarity test [duty], default 0.4, (0, 1]
polarity_duration: 1.0   # per wheel; measured over the second half [s], default 1.0, >= 0.2
pause: 0.5               # stopped between phases [s], default 0.5, >= 0
min_speed: 0.1           # slower points are dead-band and skipped by the fit [rad/s], default 0.1, > 0
min_yaw_rate: 0.05       # the polarity test needs at least this turn rate [rad/s], default 0.05, > 0
command_rate: 50.0       # motor_pwm_cmd rate (keeps the receiver's watchdog fed) [Hz], default 50, [5, 1000]
data_timeout: 10.0       # wait this long (wall time) for wheel_state, imu and a subscriber [s], default 10, > 0
ticks_per_rev: 3744      # encoder counts per wheel revolution [counts], default 3744, > 0
output: ""               # calibration YAML written at the end; empty: $ROS_HOME/mbot_calibration.yaml (~/.ros without ROS_HOME) [path], default ""
