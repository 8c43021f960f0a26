image: explore_world.pgm
mode: trinary
resolution: 0.01
origin: [-0.435000, -0.435000, 0.000000]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
