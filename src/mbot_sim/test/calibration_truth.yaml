# The simulator's default true motors written as a calibration (what a perfect calibration of
# the simulated robot finds). Used by the sim_drive rostest.
motor_polarity: [1, 1]
encoder_polarity: [1, 1]
slope_pos: [0.072, 0.060]
intercept_pos: [0.054, 0.052]
slope_neg: [0.061, 0.074]
intercept_neg: [-0.060, -0.052]
