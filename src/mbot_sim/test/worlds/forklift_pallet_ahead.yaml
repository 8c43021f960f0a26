# sim_forklift.test's scene (~scene_file on the built-in `empty` world): one pallet (defaults:
# 0.20 x 0.12 x 0.12 m, pocket 0.12 x 0.03 m, tag 0.07 m) with tag 4 on its front face, the face
# 0.25 m ahead of the start pose (the origin, facing +x) and turned toward it; a second one aside.
pallets:
  - {tag_id: 4, x: 0.31, y: 0.0, yaw: 3.14159265358979}
  - {tag_id: -1, x: -0.8, y: 0.8, yaw: 0.0, load_duty: 0.2}
