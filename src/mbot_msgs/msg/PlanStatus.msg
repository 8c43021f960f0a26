# Outcome of one planning request (topic `plan_status`, latched; also in the PlanPath response).
# The error constants mirror mbot_planner's PlanError, plus the failures of the node itself.
uint8 NONE=0                # a path was found
uint8 START_OUTSIDE_MAP=1   # the start is not inside the map
uint8 GOAL_OUTSIDE_MAP=2    # the goal is not inside the map
uint8 START_NOT_SAFE=3      # no safe cell within max_start_adjust of the start
uint8 GOAL_NOT_SAFE=4       # the goal is too close to an obstacle (and no adjustment allowed / found)
uint8 NO_PATH=5             # start and goal are not connected through safe cells
uint8 TIMEOUT=6             # max_expansions or max_time_s reached
uint8 NO_MAP=7              # no valid map has arrived yet
uint8 NO_ROBOT_POSE=8       # the start was the robot's pose, and tf could not give it
uint8 WRONG_FRAME=9         # start or goal given in another frame than the map's

Header header
string source               # what asked: "goal" (move_base_simple/goal), "service", "replan"
bool found                  # a path was found (error == NONE)
uint8 error                 # one of the constants above
string error_name           # the constant's name in CamelCase ("NoPath"; empty for NONE)
string message              # human-readable detail (also on success: adjustments made)
geometry_msgs/Point start   # the start used (adjusted or not) [m]
geometry_msgs/Point goal    # the goal used [m]
uint32 waypoints            # waypoints in the path [count]
float64 length_m            # path length [m]
float64 min_clearance_m     # smallest obstacle distance along the path [m] (0 when none)
uint32 expansions           # A* expansions [count]
float64 time_ms             # planning time [ms]
bool start_adjusted         # the start was moved to the nearest safe cell
bool goal_adjusted          # the goal was moved to the nearest safe cell
