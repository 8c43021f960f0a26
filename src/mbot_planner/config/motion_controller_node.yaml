# motion_controller_node parameters (private, ~name). Each: default, unit, meaning.
lookahead: 0.4            # default 0.4 m: Pure Pursuit lookahead L (along the path), (0, 10]
linear_gain: 1.0          # default 1.0 1/s: v = linear_gain * distance to go, > 0
angular_gain: 2.0         # default 2.0: w = angular_gain * 2 v y_L / L^2, > 0
max_linear: 0.3           # default 0.3 m/s: forward speed limit, (0, 5]
min_linear: 0.03          # default 0.03 m/s: speed floor while tracking (motor dead-band), [0, max_linear]
max_angular: 2.5          # default 2.5 rad/s: turn rate limit, (0, 20]
max_linear_accel: 0.6     # default 0.6 m/s^2: forward acceleration limit, > 0
max_angular_accel: 6.0    # default 6.0 rad/s^2: angular acceleration limit, > 0
turn_in_place_angle: 0.9  # default 0.9 rad: heading error to the lookahead point above which the robot turns in place, (0, pi]
turn_in_place_exit: 0.3   # default 0.3 rad: turning in place ends below this heading error, (0, turn_in_place_angle]
turn_gain: 3.0            # default 3.0 1/s: w = turn_gain * heading error while turning in place, > 0
goal_tolerance: 0.02      # default 0.02 m: stop when this close to the last waypoint, (0, 5]
search_window: 1.0        # default 1.0 m: the nearest path point is searched this far ahead of the last one, > 0
max_corner_cut: 0.03      # default 0.03 m: the lookahead shrinks before a corner until the straight way to the target cuts no path vertex by more than this, >= 0 (0 = off)
min_lookahead: 0.15       # default 0.15 m: the shortest lookahead max_corner_cut may use, (0, lookahead]
rate: 20.0                # default 20 Hz: control rate, [1, 1000]
pose_timeout: 0.5         # default 0.5 s: a tf map -> base_link older than this stops the robot, (0, 10]
map_frame: map            # default map: frame of the plan
base_frame: base_link     # default base_link: the robot frame
odom_frame: odom          # default odom: the pose is the latest map -> odom x the latest odom -> base_link when newer than tf's map -> base_link ('' = off)
correction_timeout: 2.0   # default 2.0 s: the oldest map -> odom (SLAM's correction) that composition may use, (0, 60]
