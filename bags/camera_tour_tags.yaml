# Tag sizes of vision_room.yaml (tag_detector_node ~tag_sizes_file format).
default: 0.08
sizes: {2: 0.10}
