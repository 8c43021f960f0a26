#!/usr/bin/env python3
"""rostest: waits for calibrate_wheels to write its YAML and compares it with the simulator's
true motors (slopes and intercepts within 5 %, polarities exact); while it runs, its diagnostics
(`<node>: calibration`) report the sweep and the step."""
import os
import time
import unittest

import rospy
import rostest
import yaml
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus


class CalibrationTest(unittest.TestCase):
    def test_recovers_true_motors(self):
        path = rospy.get_param('~output')
        expect = rospy.get_param('~expect')
        seen = []
        rospy.Subscriber('/diagnostics', DiagnosticArray, lambda a: seen.extend(
            st for st in a.status if st.name.endswith(': calibration')), queue_size=20)
        deadline = time.monotonic() + rospy.get_param('~timeout')
        while not os.path.exists(path) and time.monotonic() < deadline:
            time.sleep(0.5)
        self.assertTrue(os.path.exists(path), 'calibrate_wheels wrote no %s' % path)
        sweeps = [st for st in seen if st.message.startswith('sweep run') and st.level == DiagnosticStatus.OK]
        self.assertTrue(sweeps, 'no calibration diagnostics during the sweeps: %s' % [st.message for st in seen[-3:]])
        self.assertIn('of', {kv.key: kv.value for kv in sweeps[-1].values}['step'])
        with open(path) as f:
            got = yaml.safe_load(f)
        os.unlink(path)
        for key in ('motor_polarity', 'encoder_polarity'):
            self.assertEqual([int(v) for v in got[key]], expect[key], key)
        for key in ('slope_pos', 'intercept_pos', 'slope_neg', 'intercept_neg'):
            for i, side in enumerate(('left', 'right')):
                rospy.loginfo('%s %s: fit %.5f truth %.5f (%.2f %%)', key, side, got[key][i],
                              expect[key][i], 100 * (got[key][i] / expect[key][i] - 1))
                self.assertAlmostEqual(got[key][i], expect[key][i],
                                       delta=0.05 * abs(expect[key][i]),
                                       msg='%s[%s]' % (key, side))


if __name__ == '__main__':
    rospy.init_node('calibration_tester')
    rostest.rosrun('mbot_firmware_bridge', 'calibration_sim', CalibrationTest)
