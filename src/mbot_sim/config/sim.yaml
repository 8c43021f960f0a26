# Parameters of mbot_sim_node (private namespace). Every value below is the default.
# The virtual firmware's calibration is loaded separately into ~calibration (see
# launch/sim_core.launch); its controller (~controller) is mbot_firmware_bridge's.

# --- world and time ---
world: maze                # built-in world (empty | convex | maze | maze_gen | corridor_loop | large_floor) or the path of a map_server YAML
resolution: 0.01           # built-in world grid resolution [m], 0.005..0.1
unknown_is_wall: true      # a map YAML's unknown cells (neither free nor occupied, 205 in trinary PGM) are walls
seed: 1                    # seed of every noise generator (same seed + same commands = same output)
speedup: 1.0               # simulated seconds per wall second; 0 = as fast as the CPU allows
clock_rate: 200.0          # /clock publications per simulated second [Hz]
physics_rate: 1000.0       # largest integration step is 1/physics_rate [Hz], 100..100000
firmware_rate: 220.0       # virtual firmware loop and wheel_state rate [Hz]
ground_truth_rate: 50.0    # ground_truth/odom rate [Hz]
start_x: 0.0               # start pose in map [m]
start_y: 0.0               # [m]
start_yaw: 0.0             # [rad]
map_frame: map             # frame of ground_truth/odom
base_frame: base_link      # child frame of ground_truth/odom
laser_frame: laser         # frame of scan
imu_frame: imu_link        # frame of imu
publish_world_map: true    # publish the world on ground_truth/map (latched nav_msgs/OccupancyGrid)
scene_file: ""             # extra scene YAML (tags, cones, wall_patches, floor_marks, pallets keys) added to the world's; "" = none

# --- the simulated camera (camera/image_raw rgb8 in camera_optical, camera/camera_info); the
#     mount comes from ~robot_description's camera joints when that is set, else camera_x..pitch ---
camera_enabled: true         # publish camera/camera_info, and render camera/image_raw while subscribed
camera_rate: 10.0            # images per simulated second [Hz], 0.1..100
camera_info_file: ""         # ROS camera_calibration YAML; "" = $(find mbot_sim)/config/camera_info.yaml
camera_frame: camera_optical # frame_id of both topics (optical: z forward, x right, y down)
camera_x: 0.08               # camera_link on base_link without a robot_description [m] (URDF camera_joint)
camera_y: 0.0                # [m]
camera_z: 0.10               # [m]
camera_pitch: 0.0            # camera_link pitch on base_link, positive looks down [rad]
camera_noise_sigma: 2.0      # Gaussian pixel noise [grey levels], 0 = off, 0..50
camera_exposure_jitter: 0.05 # std dev of the per-frame exposure gain around 1, 0 = off, 0..0.5
camera_exposure_time: 0.0    # motion blur: exposure [s] of a horizontal blur by the yaw rotation (8 ms is typical), 0 = off, 0..0.1

# --- the generated maze (world: maze_gen); the start cell's centre is the origin, facing +x ---
maze_seed: 1               # seed of the maze's generator (same options = same maze), >= 0
maze_cells: 6              # cells along x (and y when maze_cells_y is 0), 2..20
maze_cells_y: 0            # cells along y, 2..20; 0 = maze_cells
maze_cell_size: 0.6        # cell pitch, wall centre line to centre line [m], 0.3..2.0
maze_wall_thickness: 0.05  # [m], 0.005..0.3; the corridor (cell size - thickness) must be >= 0.2 m
maze_loops: 0.0            # fraction of the inner walls left by the perfect maze that are removed, 0..1 (0 = perfect maze)
maze_rooms: 0              # number of open 2 x 2-cell rooms carved
maze_start: corner         # start cell: corner (the south-west cell) | middle
maze_closed_rooms: 0       # cells walled off on all four sides (unreachable pockets; never the start, the rest stays connected)
maze_boxed_start: false    # the start cell walled on all four sides

# --- virtual firmware command handling ---
cmd_timeout: 0.5           # stop when the last cmd_vel / motor_pwm_cmd is older [s]
max_linear: 1.0            # |cmd_vel linear.x| clamp [m/s]
max_angular: 8.0           # |cmd_vel angular.z| clamp [rad/s]

# --- the virtual firmware's wheel controller (mbot_firmware_bridge's WheelControllerOptions,
#     the table of the bridge's host mode; the report's gains) ---
controller:
  wheel_radius: 0.04185      # wheel radius the firmware assumes [m]
  track: 0.1557              # track the firmware assumes [m]
  wheel_kp: 0.1              # wheel-speed PID P [duty per rad/s]
  wheel_ki: 0.01             # wheel-speed PID I [duty per rad]
  wheel_kd: 1.0e-8           # wheel-speed PID D [duty s per rad]
  wheel_integral_limit: 0.3  # bound on the I term [duty]
  yaw_kp: 0.5                # yaw-rate loop P [1]
  yaw_ki: 0.0                # yaw-rate loop I [1/s]
  yaw_kd: 0.001              # yaw-rate loop D [s]
  wheel_speed_filter_tau: 0.02  # low-pass on the measured wheel speed [s]
  yaw_rate_filter_tau: 0.01  # low-pass on the gyro [s]
  use_yaw_loop: true         # correct the turn rate with the gyro
  use_feedback: true         # false: feedforward only
  max_duty: 1.0              # output clamp [duty]

# --- the true motors (what calibration should find; the report's calibration is 5-8 % off) ---
motor_truth:
  slope_pos: [0.072, 0.060]        # duty per rad/s forward [left, right]
  intercept_pos: [0.054, 0.052]    # duty where forward motion starts [left, right]
  slope_neg: [0.061, 0.074]        # duty per rad/s backward [left, right]
  intercept_neg: [-0.060, -0.052]  # duty where backward motion starts [left, right]
  time_constant: 0.05              # first-order lag of the wheel speed [s]
  speed_noise: 0.05                # std dev of the wheel speed noise while driven [rad/s]
  motor_wiring: [1, 1]             # firmware duty sign -> physical forward duty [+-1]
  encoder_wiring: [1, 1]           # physical forward counts -> firmware counts [+-1]

# --- the true body ---
kinematics_truth:
  wheel_radius: [0.04185, 0.04205925]  # true wheel radii [m] (right +0.5 % of nominal 0.04185)
  track: 0.160371                      # effective track [m] (+3 % of nominal 0.1557)
ticks_per_rev: 3744                    # encoder counts per wheel revolution (48 x 78)

# --- wheel slip (fraction of the wheel's surface speed lost) ---
slip:
  base: 0.01                 # always [fraction]
  accel_threshold: 1.0       # surface acceleration where extra slip starts [m/s^2]
  accel_gain: 0.04           # extra slip per m/s^2 above the threshold [s^2/m]
  turn_scrub: 0.04           # extra slip per rad/s of yaw rate [s/rad]
  noise: 0.005               # std dev of the random slip [fraction]
  noise_time_constant: 0.2   # correlation time of the random slip [s]
  max: 0.8                   # upper bound [fraction]

collision:
  enabled: true              # the robot stops at walls and pallets (ground_truth/collision, warning)
  robot_radius: 0.1          # collision radius [m]

# --- the forklift's lift: a DC motor on the firmware's motor slot 2 (forklift/lift_pwm in,
#     forklift/lift_encoder out) driving the forks through a lead screw ---
lift:
  speed_per_duty: 0.1        # steady-state fork speed per duty beyond the dead band [m/s]
  time_constant: 0.05        # first-order lag of the fork speed [s]
  dead_band: 0.03            # no motion while |duty - load| is within it (static friction) [duty]
  speed_noise: 0.0005        # std dev of the fork speed noise while driven [m/s]
  meters_per_tick: 1.0e-5    # fork travel per encoder count [m]
  max_travel: 0.1            # the top hard stop above the bottom one (0) [m]
  jam_height: -1.0           # a hard stop mid-travel the forks cannot pass [m]; < 0 = none
  wiring: 1                  # 1, or -1 = the motor's wires swapped (duty up drives the forks down)
  start_height: 0.0          # fork height at start; the encoder counts 0 there [m]
  encoder_rate: 100.0        # forklift/lift_encoder messages per simulated second [Hz]

# --- the fork plate on the lift (base_link; the URDF's fork_link at x = 0.10) ---
forks:
  x: 0.1                     # back edge of the plate [m]
  length: 0.06               # along base_link x [m]
  width: 0.08                # across [m]
  thickness: 0.004           # [m]
  base_height: 0.005         # underside above the floor at lift height 0 [m]
  engage_depth: 0.03         # the forks are in a pallet (lifting lifts it) with the tip this far into its pocket [m]

# --- IMU (imu_link, aligned with base_link) ---
imu:
  rate: 200.0                # [Hz]
  gyro_bias: 0.004           # constant z gyro bias at start [rad/s]
  gyro_bias_walk: 0.0002     # bias random walk [rad/s/sqrt(s)]
  gyro_noise: 0.003          # white noise per sample, each axis [rad/s]
  accel_noise: 0.03          # white noise per sample, each axis [m/s^2]
  gravity: 9.80665           # [m/s^2]
  provide_orientation: true  # false: orientation_covariance[0] = -1

# --- lidar (RPLidar A1-like) ---
lidar:
  enabled: true              # publish scan
  beams: 360                 # beams per revolution
  rate: 8.0                  # revolutions per second [Hz]
  range_min: 0.15            # closer returns are -Inf [m]
  range_max: 12.0            # no return within it is +Inf [m]
  range_noise: 0.01          # std dev of the range noise [m]
  dropout_probability: 0.02  # chance a beam has no return, reported as +Inf (REP 117)
  x: 0.0                     # laser position on base_link [m] (URDF: 0, 0)
  y: 0.0                     # [m]
  yaw: 0.0                   # laser yaw on base_link [rad]
