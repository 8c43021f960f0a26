# One pallet of the simulator's world (ground truth).
int32 id                    # index in the world file's `pallets` list
int32 tag_id                # AprilTag id on its front face (-1: none)
geometry_msgs/Pose pose     # centre of its footprint on the floor; x axis = the front face's outward normal [m]
float32 lift                # height of its underside above the floor [m] (0 when resting)
bool carried                # on the forks and lifted: it moves with the robot
