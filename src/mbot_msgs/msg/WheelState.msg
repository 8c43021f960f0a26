# Wheel telemetry of a differential-drive MBot, one sample per firmware control step.
# Arrays are indexed by wheel: LEFT = 0, RIGHT = 1. Every signed quantity is positive when
# that wheel drives the robot forward (the right motor's mirroring and the motor/encoder
# polarities from the calibration are already applied by the publisher).
uint8 LEFT=0
uint8 RIGHT=1

Header header               # stamp: time of the encoder reading
int64[2] ticks              # cumulative encoder counts since the last encoder reset [counts]
int32[2] delta_ticks        # counts since the previous sample [counts]
float32 delta_time          # time since the previous sample [s]
float32[2] velocity         # measured wheel angular velocity [rad/s]
float32[2] command_velocity # wheel angular velocity the controller is asked for [rad/s]
float32[2] pwm              # PWM duty applied to the motor, forward positive [-1..1]
