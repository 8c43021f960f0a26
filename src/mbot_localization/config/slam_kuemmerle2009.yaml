# slam_offline --params for the real datasets in ../shared/datasets/kuemmerle2009/ (SICK
# scanners, 180 beams up to 80 m, larger rooms than the maze). Keys not given keep SLAM's defaults
# (config/slam_node.yaml). Measured with seeds 1, 2, 3 (README): Intel 0.030 / 0.299 / 0.030 m,
# ACES 0.048 / 0.141 / 0.047 m translational relation error; field_update_interval 3 or 10
# instead of 5 gave 0.107 / 0.160 m on Intel and 0.481 / 0.106 m on ACES (seed 1).
max_range: 15.0            # [m] sensor model range (default 5.5)
map_max_range: 15.0        # [m] insertion range (default 5.5)
field_update_interval: 5   # rebuild the likelihood field every 5th map update (default 1)
