# Parameters of robot_control (the `stop_robot` service). Every value is the default.
stop_services: [explore/stop, cancel_goal]   # std_srvs/Trigger services stop_robot calls (not advertised: skipped)
stop_actions: [forklift]                     # action servers whose every goal stop_robot cancels
hold_time: 1.0                               # [s] zero cmd_vel published this long
hold_rate: 20.0                              # [Hz] rate of those zero commands
service_timeout: 1.0                         # [s] wait at most this long for each stop service
