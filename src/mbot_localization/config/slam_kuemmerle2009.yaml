# slam_offline --params for the real datasets in ../shared/datasets/kuemmerle2009/ (SICK
# scanners, 180 beams up to 80 m, larger buildings than the maze, longer loops). Keys not given
# keep SLAM's defaults (config/slam_node.yaml). Measured numbers: README.
max_range: 15.0            # [m] sensor model range (default 5.5)
map_max_range: 15.0        # [m] insertion range (default 5.5)
loop_window_xy: 1.0        # [m] largest closure search half-width (default 0.5)
loop_window_base: 0.3      # [m] closure search half-width ... (default 0.15)
loop_window_per_m: 0.05    # [m/m] ... plus this per metre travelled (default 0.01)
field_update_interval: 5   # rebuild the tracking map's likelihood field every 5th scan between nodes (default 1): 15 m beams make large maps
sigma_hit: 0.03           # [m] likelihood field hit std (default 0.05): SICK ranges are more precise than the MBot's lidar
