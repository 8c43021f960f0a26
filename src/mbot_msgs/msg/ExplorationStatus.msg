# State of the frontier explorer (topic `exploration_status`).
uint8 IN_PROGRESS=0         # driving to frontiers
uint8 RETURNING_HOME=1      # no reachable frontier left, driving back to the start
uint8 COMPLETE=2            # map complete and robot back home
uint8 FAILED=3              # cannot continue; see `reason`

Header header
uint8 state                 # one of the constants above
uint32 frontier_count       # frontiers currently known [count]
float32 explored_area       # area of known (free or occupied) cells [m^2]
string reason               # human-readable explanation of the state (empty when none)
