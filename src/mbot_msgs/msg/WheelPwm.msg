# Open-loop PWM command for both motors (topic `motor_pwm_cmd`), used by wheel calibration.
# Forward-positive convention as in WheelState; the receiver applies the motor polarity.
# Receiving one switches the drive to PWM mode until the next `cmd_vel`.
Header header
float32[2] pwm              # PWM duty for LEFT (0) and RIGHT (1) [-1..1]
