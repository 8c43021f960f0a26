# Cones known so far (topic `cones`).
Header header               # frame_id is `map`
Cone[] cones
