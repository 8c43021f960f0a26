# Edge of each tag's black square [m] (mbot_vision tag_detector_node ~tag_sizes_file, detect_tags
# --tag-sizes-file). Ids not under `sizes` have `default`.
default: 0.065        # [m] replaces ~tag_size; the dataset's / Duckietown's print size
sizes: {}             # id: size [m], e.g. {0: 0.10, 7: 0.05}
