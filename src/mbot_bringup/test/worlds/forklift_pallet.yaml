# The forklift rostests' scene (mbot_sim ~scene_file, added to the built-in `empty` world: a 4 x 4 m
# arena, walls at x, y = -1.5 and 2.5): one pallet with tag 10 on its front face, 1.1 m ahead of the
# start pose (the origin, facing +x), 8 degrees to the left, its face turned 14 degrees away from
# head-on. Pallet geometry: mbot_sim's defaults (0.20 x 0.12 m footprint, 0.12 m high, one 0.12 m x
# 0.03 m pocket, 0.07 m tag).
pallets:
  - {tag_id: 10, x: 1.1, y: 0.15, yaw: 2.9}
