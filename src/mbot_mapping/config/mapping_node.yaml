# Parameters of mapping_node (private namespace). Every value below is the default.
# --- grid ---
resolution: 0.05        # cell edge [m], (0, 10]
width: 200              # initial columns [cells], >= 1
height: 200             # initial rows [cells], >= 1
origin_x: -5.0          # world x of the grid's lower-left corner [m]
origin_y: -5.0          # world y of the grid's lower-left corner [m]
grow: true              # grow the grid when a scan reaches beyond its edge
grow_margin: 40         # extra cells added beyond the needed extent when growing [cells], >= 0
max_cells: 25000000     # growth never makes width*height exceed this [cells]
# --- scan insertion (int8 log-odds, saturating at +-127) ---
hit_odds: 3             # log-odds added where a beam ends [1, 127]
miss_odds: 1            # log-odds removed from every cell a beam passes [0, 127]
max_range: 5.5          # usable range [m]: longer beams clear up to it and mark no hit
inf_clears: false       # +Inf (no return, REP 117) clears up to max_range (off: dropouts are +Inf)
ray_method: bresenham   # bresenham | step (divide-and-step-along-ray)
step_cells: 0.5         # step of the step method [cells], (0, 10]
deskew: true            # per-beam de-skew: each beam from the pose at its own time
# --- poses ---
pose_source: tf         # tf (map_frame -> base_frame) | topic (nav_msgs/Odometry on pose_topic)
pose_topic: ground_truth/odom  # used when pose_source is topic (relative name)
map_frame: map          # frame of the map and of the poses
base_frame: base_link   # robot frame; the laser pose comes from tf base_frame -> scan frame
pose_wait: 0.5          # how long a scan may wait for poses covering its last beam [s], [0, 10]
pose_tolerance: 0.05    # pose-topic data may end this much before/after a beam [s], [0, 1]
# --- output ---
publish_rate: 1.0       # map publications per second [Hz], (0, 100]
probability: false      # false: map values 100/0/-1; true: round(100 p) for known cells
log_odds_scale: 0.1     # natural log-odds per int8 unit for probability [1/unit], (0, 10]
save_path: mbot_map.yaml  # file written by the save_map service (.yaml + .pgm, or .map); relative to the node's cwd (~/.ros)
