# State of the path follower (topic `follow_status`, latched; published on every change).
uint8 IDLE=0                # no path
uint8 TURNING=1             # turning in place towards the path
uint8 TRACKING=2            # following the path (Pure Pursuit)
uint8 ARRIVED=3             # within goal_tolerance of the last waypoint, stopped
uint8 STALE_POSE=4          # has a path but no recent robot pose: stopped

Header header
uint8 state                 # one of the constants above
string state_name           # "idle", "turning", "tracking", "arrived", "stale_pose"
float64 distance_to_go      # remaining path length [m] (0 when idle)
string message              # why, where there is a reason (a rejected plan, a stale pose)
