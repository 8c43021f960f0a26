#!/usr/bin/env python3
"""rostest: every node of the package refuses an invalid parameter at start-up: it exits with
status 1 and a FATAL line naming the parameter (no node runs misconfigured)."""
import subprocess
import unittest

import rostest

CASES = [
    ('odometry_node', ['_track:=-0.1'], 'track'),
    ('odometry_node', ['_ticks_per_rev:=0'], 'ticks_per_rev'),
    ('odometry_node', ['_odom_frame:=base_link'], 'odom_frame'),
    ('mbot_bridge_node', ['_control_mode:=warp'], 'control_mode'),
    ('mbot_bridge_node', ['_cmd_timeout:=0'], 'cmd_timeout'),
    ('mbot_bridge_node', ['_calibration/slope_pos:=[-1.0, 0.06]'], 'slope_pos'),
    ('mbot_bridge_node', ['_calibration/motor_polarity:=[1]'], 'motor_polarity'),
    ('mbot_bridge_node', ['_lift/motor_polarity:=0'], 'lift/motor_polarity'),
    ('mbot_bridge_node', ['_lift/encoder_polarity:=2'], 'lift/encoder_polarity'),
    ('calibrate_wheels', ['_runs:=0'], 'runs'),
    ('calibrate_wheels', ['_max_duty:=1.5'], 'max_duty'),
]


class BadParamsTest(unittest.TestCase):
    def test_nodes_refuse_invalid_parameters(self):
        for i, (node, args, name) in enumerate(CASES):
            cmd = ['rosrun', 'mbot_firmware_bridge', node, '__name:=bad_params_%d' % i] + args
            p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=30)
            out = p.stdout.decode(errors='replace')
            self.assertEqual(p.returncode, 1, '%s %s: exit %d\n%s' % (node, args, p.returncode, out))
            self.assertIn('FATAL', out, out)
            self.assertIn(name, out, out)


if __name__ == '__main__':
    rostest.rosrun('mbot_firmware_bridge', 'bad_params', BadParamsTest)
