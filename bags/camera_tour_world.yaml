# bags/camera_tour.bag's world: a copy of mbot_bringup/test/worlds/vision_room.yaml (record_bag.sh camera_tour)
# A 3 m x 2 m room for the simulated-camera rostests (sim_vision*.test): seen from the start
# pose (the origin, facing +x) two AprilTags (one free-standing 1 m ahead of the camera, one on
# the far wall), three cones, a red patch on the far wall and a yellow mark on the floor; facing
# -x (start_yaw pi) only a bare wall. The checker reads the truth from this file.
image: camera_tour_world.pgm
resolution: 0.05
origin: [-0.5, -1.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
wall_height: 0.25
tags:
  - {id: 1, size: 0.08, x: 1.03, y: 0.31, z: 0.10, yaw: 3.14159265}
  - {id: 2, size: 0.10, x: 2.3985, y: 0.20, z: 0.12, yaw: 3.14159265}  # 1.5 mm before the far wall's face (x = 2.4)
cones:
  - {colour: red, x: 0.77, y: -0.12}
  - {colour: green, x: 0.87, y: 0.42}
  - {colour: blue, x: 1.35, y: -0.59}
wall_patches:
  - {x: 2.3985, y: 0.55, z: 0.15, yaw: 3.14159265, width: 0.12, height: 0.08, colour: [200, 30, 30]}
floor_marks:
  - {x: 0.55, y: 0.05, width: 0.10, length: 0.10, yaw: 0.0, colour: [230, 210, 30]}
