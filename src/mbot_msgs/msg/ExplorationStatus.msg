# State of the frontier explorer (topic `exploration_status`; published at 1 Hz and on every
# change). The constants keep their numbers; IDLE was added last.
uint8 IN_PROGRESS=0         # driving to frontiers
uint8 RETURNING_HOME=1      # no reachable frontier left, driving back to the start
uint8 COMPLETE=2            # map complete and robot back home
uint8 FAILED=3              # cannot continue; see `reason`
uint8 IDLE=4                # not started (autostart off, or stopped with explore/stop)

Header header
uint8 state                 # one of the constants above
uint32 frontier_count       # frontiers currently known [count]
float32 explored_area       # area of known (free or occupied) cells [m^2]
string reason               # human-readable explanation of the state (empty when none)
float32 distance_m          # distance driven since the start of the exploration [m]
float32 elapsed_s           # time since the start of the exploration [s]
uint32 target_switches      # times the explorer dropped a target for a better one [count]
uint32 frontiers_blacklisted  # frontier targets given up on (failed to plan, no progress) [count]
