# One AprilTag seen by the camera.
int32 id                    # tag id within its family
string family               # tag family, e.g. "tag36h11"
float64 size                # edge length of the tag's black square [m]
float64[8] corners          # pixel corners x0 y0 x1 y1 x2 y2 x3 y3, counter-clockwise from bottom-left [px]
geometry_msgs/PoseWithCovarianceStamped pose  # tag pose in the camera optical frame [m, rad]
float32 decision_margin     # AprilTag decision margin (higher is more certain) [unitless]
