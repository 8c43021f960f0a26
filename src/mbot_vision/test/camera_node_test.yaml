# camera_node.test: the shipped parameters, but reopening every 0.3 s (instead of 2 s) so that
# the node on a missing device makes many attempts (warned about throttled) within the test.
reopen_period: 0.3
