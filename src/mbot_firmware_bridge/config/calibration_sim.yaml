# Wheel calibration of an MBot Classic: the report's mean values (motor A = left, B = right).
# Written by `rosrun mbot_firmware_bridge calibrate_wheels`; read by the bridge (host-control
# mode), the wheel controller and the simulator's virtual firmware. Each key is [left, right].
# Speeds are wheel angular velocities [rad/s]; duties are PWM duty cycles [-1..1]; both are
# positive when the wheel drives the robot forward.
motor_polarity: [1, 1]            # sign from forward duty to the firmware's duty [+-1]
encoder_polarity: [1, 1]          # sign from the firmware's counts to forward counts [+-1]
slope_pos: [0.068, 0.063]         # duty per rad/s, forward
intercept_pos: [0.050, 0.056]     # duty where forward motion starts (>= 0)
slope_neg: [0.064, 0.070]         # duty per rad/s, backward
intercept_neg: [-0.065, -0.048]   # duty where backward motion starts (<= 0)

# --- kinematic calibration (UMBmark) ---
# Written by mbot_bringup's umbmark (roslaunch mbot_bringup umbmark.launch, simulator):
# 5 + 5 runs of a 1.00 m square at 0.25 m/s, turn_rate 2.50 rad/s,
# following encoder odometry with track 0.155700 m and wheel radii [0.041850, 0.041850] m; E_b 1.11629, E_d 1.00478.
# Simulator seed 0.
wheel_radius: [0.0417503, 0.0419497]  # effective wheel radii [left, right] [m]
track: 0.173807                  # effective track [m]
