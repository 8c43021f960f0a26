# Parameters of ground_truth_localization (simulation only). Every value is the default.
map_frame: map                 # parent frame of the published transform
odom_frame: odom               # child frame of the published transform
base_frame: base_link          # the frame odometry moves
