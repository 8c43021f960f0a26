# Parameters of teleop_keyboard (private, ~name): mbot_bringup.params TELEOP_PARAMS.
linear_speed: 0.2    # [m/s] forward speed of `w` (Shift: twice), > 0
angular_speed: 1.5   # [rad/s] turn rate of `a` / `d` (Shift: twice), > 0
rate: 20.0           # [Hz] command rate while a key is held, > 0
key_timeout: 0.6     # [s] wall time a key keeps driving after its last event (longer than the terminal's key-repeat delay), > 0
