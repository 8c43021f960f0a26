# State of the forklift's lift (topic `forklift_state`).
uint8 IDLE=0                # lift at rest, nothing carried
uint8 MOVING=1              # lift moving to `target_height`
uint8 HOLDING=2             # lift at height with a load
uint8 FAULT=3               # actuator fault; see `reason`

Header header
uint8 state                 # one of the constants above
float32 height              # measured fork height above the floor [m]
float32 target_height       # commanded fork height [m]
bool carrying               # a pallet is on the forks
string reason               # explanation when state is FAULT (empty otherwise)
