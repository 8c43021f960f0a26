# planner_node parameters (private, ~name). Each: default, unit, meaning.
robot_radius: 0.1               # default 0.1 m: the robot's radius (the simulator's collision radius), (0, 10)
safety_margin: 0.02             # default 0.02 m: cells closer than robot_radius + this to an obstacle are not traversable, [0, 10)
max_distance_with_cost: 0.3     # default 0.3 m: cells closer than this to an obstacle cost extra, [0, 100)
cost_factor: 5.0                # default 5.0: cost per metre = 1 + cost_factor * (max_distance_with_cost - d)^cost_exponent, [0, 1e6)
cost_exponent: 1.0              # default 1.0: exponent of the clearance cost, (0, 10]
max_expansions: 0               # default 0 (unlimited): Timeout after this many expanded cells, >= 0
max_time_s: 0.5                 # default 0.5 s: Timeout after this wall time, >= 0 (0 = unlimited)
max_start_adjust: 0.3           # default 0.3 m: a start inside the inflated zone plans from the nearest safe cell within this, [0, 100)
allow_goal_adjust: false        # default false: a goal that is not safe uses the nearest safe cell (within max_goal_adjust) instead of GoalNotSafe
max_goal_adjust: 0.3            # default 0.3 m: search radius for allow_goal_adjust, [0, 100)
simplify: true                  # default true: drop collinear waypoints and shortcut by line of sight
landmarks: 4                    # default 4: landmarks of the ALT heuristic (one Dijkstra each per map update), 0..16; 0 = octile only
landmark_refresh_plans: 20      # default 20: on a changing map the landmarks are kept valid incrementally (relaxed graph); after this many plans on an unchanged map they are recomputed from scratch, >= 0; 0 = never
shortcut_clearance: 0.25        # default 0.25 m: a shortcut keeps min(this, the clearance at the corners it skips), [0, 100)
occupied_threshold: 50          # default 50: map values >= this are obstacles, 1..100
unknown_is_obstacle: true       # default true: unknown cells (-1) are obstacles
distance_cap: 1.0               # default 1.0 m: obstacle distances are capped here (exact below; makes map updates incremental); 0 = no cap; else >= max_distance_with_cost, shortcut_clearance, robot_radius + safety_margin
map_frame: map                  # default map: frame of the map, goals and plans
base_frame: base_link           # default base_link: the robot frame (start of goal plans)
tf_timeout: 0.5                 # default 0.5 s: wait this long for tf map -> base_link when a plan starts at the robot, [0, 10]
publish_distance_grid: true     # default true: publish ~distance_grid (nav_msgs/OccupancyGrid) for rviz
publish_inflated_zone: true     # default true: publish ~inflated_zone (nav_msgs/OccupancyGrid) for rviz: 100 within robot_radius of an obstacle, 50 within robot_radius + safety_margin
distance_grid_display_max: 0.5  # default 0.5 m: ~distance_grid shows 100 at an obstacle falling to 0 at this distance, > 0
