# Sizes of the rostest's rendered tags (tag_detector_check.py): tag 7 is larger than the rest.
default: 0.10
sizes: {7: 0.16}
