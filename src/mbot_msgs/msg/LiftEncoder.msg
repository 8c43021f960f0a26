# The forklift lift's motor slot (slot 2 of MOTOR_PWM_CMD / ENCODERS): encoder count and the
# duty applied (topic `forklift/lift_encoder`, from mbot_bridge_node in host mode or mbot_sim).
# Signs: positive counts and duty are "up" after the publisher's lift polarities.
Header header
int64 ticks                 # encoder count of slot 2 [counts]
int32 delta_ticks           # change since the previous message [counts]
float32 delta_time          # time since the previous message [s]
float32 duty                # duty applied to the lift motor now, [-1, 1], positive = up
