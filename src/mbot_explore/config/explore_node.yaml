# explore_node parameters (private, ~name). Every value here is the code default.
# The planner's options below shape the path costs and the clearance: set them to planner_node's.
robot_radius: 0.1             # default 0.1 [m] robot radius (planner_node's)
safety_margin: 0.02           # default 0.02 [m] extra clearance; safe when distance >= radius + margin (planner_node's)
max_distance_with_cost: 0.3   # default 0.3 [m] clearance cost below this distance (planner_node's)
cost_factor: 5.0              # default 5.0 [1/m^exp] clearance cost factor (planner_node's)
cost_exponent: 1.0            # default 1.0 [-] clearance cost exponent (planner_node's)
max_start_adjust: 0.3         # default 0.3 [m] search radius for a safe start cell (planner_node's)
occupied_threshold: 50        # default 50 [-] map values >= this are obstacles (planner_node's)
unknown_is_obstacle: true     # default true [-] unknown cells are obstacles for the clearance (planner_node's)
distance_cap: 1.0             # default 1.0 [m] distance grid cap: map updates touch the changed box only (planner_node's)
# Frontier goal cells and information gain.
lidar_range: 3.0              # default 3.0 [m] a goal must see a frontier cell within this; gain radius
goal_search_radius: 1.5       # default 1.5 [m] how far from its frontier (through free cells) a goal may be
max_view_checks: 16           # default 16 [cells] frontier cells tried per candidate goal for the line of sight
goal_clearance: 0.2           # default 0.2 [m] a goal cell needs obstacle distance >= max(this, robot_radius + safety_margin)
gain_rays: 72                 # default 72 [rays] gain = unknown area visible from the goal (occupied cells block); 0 = all unknown area within lidar_range
# Staging points: a goal the planner cannot reach yet (unknown cells too close to the way, e.g.
# a corner's shadow) is approached as far as it is reachable, along a relaxed path.
staging: true                 # default true [-] approach unreachable goals through staging points
staging_unknown_cost: 2.0     # default 2.0 [-] relaxed path: cost per metre through unknown cells (known free: 1)
staging_max_distance: 2.0     # default 2.0 [m] relaxed path: at most this far outside the planner's safe region
# Target choice.
cost_weight: 1.0              # default 1.0 [1/m] score per metre of planned path cost
gain_weight: 0.1              # default 0.1 [1/m^2] score per m^2 of unknown area within lidar range
min_frontier_length: 0.3      # default 0.3 [m] shorter frontiers only when no longer one is reachable
replan_period: 3.0            # default 3.0 [s] a committed target is re-evaluated this often
hysteresis: 1.0               # default 1.0 [score] another target must be better by this to switch
reached_distance: 0.15        # default 0.15 [m] the target is reached this close
progress_timeout: 20.0        # default 20.0 [s] no approach within this: the target is blacklisted
progress_distance: 0.2        # default 0.2 [m] path-cost decrease that counts as progress
blacklist_radius: 0.4         # default 0.4 [m] radius of a blacklisted area
match_radius: 0.5             # default 0.5 [m] the target follows its frontier's goal within this
revisit_delay: 5.0            # default 5.0 [s] a reached target's area, or one whose frontier disappeared, is skipped this long (the second time: until the final retry)
keep_target_when_seen: false  # default false [-] true: the report's commitment, a target whose frontier disappeared is driven to until reached or replan_period passed
# State machine.
stuck_timeout: 60.0           # default 60.0 [s] FAILED when the robot moves less than stuck_distance this long
stuck_distance: 0.1           # default 0.1 [m] movement that counts as progress
localization_grace: 5.0       # default 5.0 [s] localization LOST (or no fresh robot pose) longer than this: FAILED
home_tolerance: 0.05          # default 0.05 [m] home reached within this
home_plan_attempts: 5         # default 5 [count] consecutive failed plans home before FAILED
min_free_area: 1.0            # default 1.0 [m^2] no reachable frontier with less free space known: FAILED (boxed in)
# Node.
map_frame: map                # default map [-] frame of the map, goals and plans
base_frame: base_link         # default base_link [-] the robot's frame
rate: 4.0                     # default 4.0 [Hz] decision cycles
status_rate: 1.0              # default 1.0 [Hz] exploration_status and frontiers (also on every change)
autostart: true               # default true [-] start when a map and the robot's pose exist
save_map_to: ''               # default '' [-] map_server YAML written on COMPLETE (empty: none)
recovery_after: 8.0           # default 8.0 [s] no progress this long: back up, turn in place, replan
backup_distance: 0.1          # default 0.1 [m] recovery: back up this far (when the space behind is safe)
backup_speed: 0.08            # default 0.08 [m/s] recovery: backing speed
turn_angle: 1.57              # default 1.57 [rad] recovery: turn in place by this
turn_speed: 1.0               # default 1.0 [rad/s] recovery: turning speed
home_retry_period: 2.0        # default 2.0 [s] between two plans home after a failure
completion_delay: 3.0         # default 3.0 [s] no target left this long (the map catches up) before returning home
pose_timeout: 2.0             # default 2.0 [s] a robot pose (tf map -> base_link) older than this is stale: stop (after localization_grace: FAILED)
