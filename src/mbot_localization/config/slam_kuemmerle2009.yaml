# slam_offline --params for the real datasets in ../shared/datasets/kuemmerle2009/ (SICK
# scanners, 180 beams up to 80 m, larger rooms than the maze). Keys not given keep SLAM's defaults
# (config/slam_node.yaml).
max_range: 15.0       # [m] sensor model range (default 5.5)
map_max_range: 15.0   # [m] insertion range (default 5.5)
sigma_hit: 0.1        # [m] likelihood field hit std (default 0.05). Intel: 0.05 gave 0.245 m, 0.1 gave 0.055 m; ACES: 0.05 gave 0.081 m, 0.1 gave 0.172 m
