# Wheel calibration of a stock MBot Classic as the bridge sees it: the firmware's right motor
# slot is mirrored, so both of the right wheel's polarities are -1. Slopes and intercepts are
# the report's mean values. Replace with the output of `calibrate_wheels` for your robot.
# Each key is [left, right]; speeds in rad/s, duties in [-1..1], forward positive.
motor_polarity: [1, -1]           # sign from forward duty to the firmware's duty [+-1]
encoder_polarity: [1, -1]         # sign from the firmware's counts to forward counts [+-1]
slope_pos: [0.068, 0.063]         # duty per rad/s, forward
intercept_pos: [0.050, 0.056]     # duty where forward motion starts (>= 0)
slope_neg: [0.064, 0.070]         # duty per rad/s, backward
intercept_neg: [-0.065, -0.048]   # duty where backward motion starts (<= 0)
