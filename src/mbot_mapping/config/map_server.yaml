# Parameters of map_server (private namespace).
map_file: ""            # map to serve: map_server .yaml or BotLab .map (required; set by launch/map_server.launch)
frame_id: map           # frame_id of the published map
