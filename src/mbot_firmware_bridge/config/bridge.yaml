# Parameters of mbot_bridge_node (private, ~name). Loaded by launch/bridge.launch; the
# calibration is loaded separately into ~calibration (config/calibration_robot.yaml).
# Serial link
port: /dev/mbot_lcm          # binary-protocol device of the Pico [path], default /dev/mbot_lcm
baud: 115200                 # nominal baud rate (irrelevant over USB CDC) [baud], default 115200, > 0
reconnect_period: 1.0        # poll for a vanished/absent device this often [s], default 1.0, > 0
read_rate: 500.0             # read the device this often [Hz], default 500, [10, 5000]
timesync_rate: 10.0          # TIMESYNC (feeds the firmware's 1 s watchdog) [Hz], default 10, [2, 1000]
stats_period: 10.0           # log the decoder's frame/rejection counters this often [s], default 10, > 0
battery_channel: 3           # ANALOG_IN channel holding the battery voltage (the firmware's BATT (V)), default 3, 0..3
battery_warn_voltage: 10.0   # diagnostics WARN below this battery voltage [V], default 10.0, >= 0 (0: never)
link_timeout: 0.5            # diagnostics ERROR when no frame arrived from the firmware this long [s], default 0.5, > 0
# Commands
control_mode: firmware       # firmware: cmd_vel -> VEL_CMD; host: cmd_vel -> wheel controller -> MOTOR_PWM_CMD [string], default firmware
cmd_timeout: 0.5             # stop when the last cmd_vel/motor_pwm_cmd is older than this; also the lift duty's watchdog (forklift/lift_pwm) [s], default 0.5, > 0
max_linear: 0.8              # |cmd_vel.linear.x| clamp [m/s], default 0.8, > 0
max_angular: 4.0             # |cmd_vel.angular.z| clamp [rad/s], default 4.0, > 0
ticks_per_rev: 3744          # encoder counts per wheel revolution, host-mode speed measurement [counts], default 3744, > 0
# Published messages
imu_frame: imu_link          # frame_id of imu [string], default imu_link
odom_frame: odom             # frame_id of firmware_odom [string], default odom
base_frame: base_link        # child_frame_id of firmware_odom [string], default base_link
gyro_variance: 0.00001       # imu angular_velocity_covariance diagonal [(rad/s)^2], default 1e-5, >= 0
accel_variance: 0.001        # imu linear_acceleration_covariance diagonal [(m/s^2)^2], default 1e-3, >= 0
orientation_variance: 0.001  # imu orientation_covariance diagonal [rad^2], default 1e-3, >= 0
# Host-mode wheel controller (~controller/..., read by readControllerOptions; defaults = report's gains)
controller:
  wheel_radius: 0.04185      # [m], default 0.04185, > 0
  track: 0.1557              # [m], default 0.1557, > 0
  wheel_kp: 0.1              # wheel-speed PID P [duty per rad/s], default 0.1, >= 0
  wheel_ki: 0.01             # wheel-speed PID I [duty per rad], default 0.01, >= 0
  wheel_kd: 1.0e-8           # wheel-speed PID D [duty s per rad], default 1e-8, >= 0
  wheel_integral_limit: 0.3  # bound on the I term [duty], default 0.3
  yaw_kp: 0.5                # yaw-rate loop P [1], default 0.5, >= 0
  yaw_ki: 0.0                # yaw-rate loop I [1/s], default 0.0, >= 0
  yaw_kd: 0.001              # yaw-rate loop D [s], default 1e-3, >= 0
  wheel_speed_filter_tau: 0.02  # low-pass on measured wheel speed [s], default 0.02, >= 0
  yaw_rate_filter_tau: 0.01  # low-pass on the gyro [s], default 0.01, >= 0
  use_yaw_loop: true         # correct the turn rate with the gyro [bool], default true
  use_feedback: true         # false: feedforward only [bool], default true
  max_duty: 1.0              # output clamp [duty], default 1.0, (0, 1]
# Forklift lift on motor slot 2 / encoder channel 3 (~lift/...; lift commands need control_mode host)
lift:
  motor_polarity: 1          # up-positive lift duty (forklift/lift_pwm) -> firmware slot-2 duty sign [+-1], default 1
  encoder_polarity: 1        # firmware slot-2 counts -> up-positive counts (forklift/lift_encoder) sign [+-1], default 1
