# Parameters of static_tf (private namespace). Every value is the default.
transforms: []                 # [{parent, child, x, y, z, yaw}, ...] [m, rad]; x, y, z, yaw default 0; empty is a fatal error
