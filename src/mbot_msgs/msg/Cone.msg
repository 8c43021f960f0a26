# A coloured cone located in the map.
string colour               # colour name, e.g. "red", "orange", "yellow", "green", "blue", "violet"
geometry_msgs/Point position  # position in the `map` frame [m]
float32 confidence          # best detection confidence seen so far [0..1]
uint32 sightings            # number of detections merged into this cone [count]
