# Parameters of tag_detector_node (private namespace). Every value is the default; the
# measurements behind them are in the README ("Tuning").
families: [tag36h11]           # tag families, one library detector each
decimate: 1.0                  # quad search on an image shrunk by this factor, >= 1 (2 loses 22 of the 71 real tags)
threads: 1                     # library threads, >= 1
blur: 0.0                      # Gaussian sigma before the quad search, >= 0 [px] (0.8 loses 6 of the 71 real tags)
refine_edges: true             # snap quad edges to the gradient (corner error median 0.13 px; off: 0.29 px)
max_hamming: 0                 # corrected bits accepted, 0..2 [bits] (every real tag decodes with 0)
min_margin: 30.0               # smallest decision margin, >= 0 (real tags >= 52, rendered tags > 20 px >= 45)
min_side_px: 10.0              # shortest quad edge, >= 0 [px]
min_edge_ratio: 0.15           # shortest / longest quad edge, 0..1
tag_size: 0.065                # edge of the black square of tags not in tag_sizes_file, > 0 [m]
tag_sizes_file: ''             # YAML with default and sizes (id: size); empty: every tag is tag_size
corner_sigma: 0.5              # corner noise behind the pose covariance, > 0 [px]
refine_pose: true              # Levenberg-Marquardt refinement of the PnP pose
publish_tf: true               # tf camera frame -> tag_<id> per detected tag
camera_frame: camera_optical   # parent frame when the image header has no frame_id
tag_frame_prefix: tag_         # child frame: prefix + id (other families: prefix + family + _ + id)
