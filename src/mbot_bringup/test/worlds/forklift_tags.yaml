# Tag sizes of the forklift rostests (tag_detector_node ~tag_sizes_file format): mbot_sim's pallet tag.
default: 0.07
sizes: {}
