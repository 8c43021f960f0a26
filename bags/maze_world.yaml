image: maze_world.pgm
mode: trinary
resolution: 0.01
origin: [-0.505, -1.7049999999999998, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
