#!/usr/bin/env python3
"""rostest of odometry_node: two instances (gyrodometry + tf, encoders only) on the same
wheel_state/imu stream; slip, bad input (NaN gyro, delta_time <= 0, out-of-order, dropped
samples), imu arriving after its wheel_state, a time jump back, the reset service and the
shipped config."""
import math
import threading
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from mbot_common import yaw_from_quaternion
from mbot_msgs.msg import WheelState
from mbot_msgs.srv import ResetOdometry
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu
from tf2_msgs.msg import TFMessage

M_PER_TICK = 2 * math.pi * 0.04185 / 3744
TRACK = 0.1557


class Collector:
    def __init__(self, topic):
        self.lock = threading.Lock()
        self.msgs = []
        rospy.Subscriber(topic, Odometry, self.cb, queue_size=1000)

    def cb(self, m):
        with self.lock:
            self.msgs.append(m)

    def count(self):
        with self.lock:
            return len(self.msgs)

    def last(self):
        with self.lock:
            return self.msgs[-1]


class OdometryNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('odometry_node_tester')
        cls.gyro = Collector('odom')
        cls.enc = Collector('odom_encoders')
        cls.dec = Collector('odom_decimated')
        cls.tf_lock = threading.Lock()
        cls.tf_children = []
        rospy.Subscriber('/tf', TFMessage, cls.on_tf, queue_size=1000)
        cls.wheel_pub = rospy.Publisher('wheel_state', WheelState, queue_size=1000)
        cls.imu_pub = rospy.Publisher('imu', Imu, queue_size=1000)
        deadline = rospy.Time.now() + rospy.Duration(20)
        while (cls.wheel_pub.get_num_connections() < 3 or cls.imu_pub.get_num_connections() < 1
               ) and rospy.Time.now() < deadline:
            rospy.sleep(0.1)
        rospy.wait_for_service('reset_odometry', 20)
        rospy.wait_for_service('reset_odometry_encoders', 20)
        rospy.wait_for_service('reset_odometry_decimated', 20)
        rospy.sleep(0.5)
        cls.stamp = rospy.Time.now().to_sec()
        cls.ticks = [0, 0]
        cls.diag = []
        rospy.Subscriber('/diagnostics', DiagnosticArray, cls.diag.append, queue_size=100)

    @classmethod
    def on_tf(cls, msg):
        with cls.tf_lock:
            for t in msg.transforms:
                cls.tf_children.append((t.header.frame_id, t.child_frame_id,
                                        t.transform.translation.x, yaw_from_quaternion(t.transform.rotation)))

    def send(self, dl, dr, gyro, dt=0.01, stamp_step=None, publish=True, imu_count=2):
        """Sends `imu_count` imu samples then one wheel_state of (dl, dr) ticks over dt."""
        cls = type(self)
        step = dt if stamp_step is None else stamp_step
        for k in range(imu_count):
            # Stamped inside the coming wheel_state interval, as a real imu would be.
            imu = Imu()
            imu.header.frame_id = 'imu_link'
            imu.header.stamp = rospy.Time.from_sec(cls.stamp + step * (k + 1) / imu_count)
            imu.angular_velocity.z = gyro
            self.imu_pub.publish(imu)
        rospy.sleep(0.002)
        cls.stamp += step
        cls.ticks = [cls.ticks[0] + dl, cls.ticks[1] + dr]
        if not publish:
            return
        w = WheelState()
        w.header.stamp = rospy.Time.from_sec(cls.stamp)
        w.ticks = list(cls.ticks)
        w.delta_ticks = [dl, dr]
        w.delta_time = dt
        self.wheel_pub.publish(w)
        rospy.sleep(0.004)

    def wait_for(self, col, n, timeout=5.0):
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while col.count() < n and rospy.Time.now() < deadline:
            rospy.sleep(0.01)
        self.assertGreaterEqual(col.count(), n, 'no odometry received')

    def reset(self, x=0.0, y=0.0, theta=0.0):
        for name in ('reset_odometry', 'reset_odometry_encoders', 'reset_odometry_decimated'):
            res = rospy.ServiceProxy(name, ResetOdometry)(x, y, theta)
            self.assertTrue(res.success, res.message)

    def pose(self, col):
        m = col.last()
        return m.pose.pose.position.x, m.pose.pose.position.y, yaw_from_quaternion(m.pose.pose.orientation)

    def test_1_config_loaded(self):
        # Every key of config/odometry.yaml reached both nodes' private namespaces.
        for ns in ('/odometry', '/odometry_encoders'):
            self.assertAlmostEqual(rospy.get_param(ns + '/gyro_threshold'), 0.125)
            self.assertEqual(rospy.get_param(ns + '/ticks_per_rev'), 3744)
            self.assertEqual(rospy.get_param(ns + '/base_frame'), 'base_link')
        self.assertFalse(rospy.get_param('/odometry_encoders/use_gyro'))
        self.assertFalse(rospy.get_param('/odometry_encoders/publish_tf'))

    def test_1b_publish_rate_decimates(self):
        """publish_rate 20 Hz on 100 Hz steps: a fifth of the messages, the same pose."""
        self.reset()
        rospy.sleep(0.2)
        d0, e0 = self.dec.count(), self.enc.count()
        for _ in range(100):
            self.send(10, 12, 0.0)
        self.wait_for(self.enc, e0 + 100)
        rospy.sleep(0.3)
        got = self.dec.count() - d0
        self.assertGreaterEqual(got, 18)
        self.assertLessEqual(got, 22)
        stamps = [m.header.stamp.to_sec() for m in list(self.dec.msgs)[d0:]]
        gaps = [b - a for a, b in zip(stamps, stamps[1:])]
        self.assertTrue(all(abs(g - 0.05) < 0.006 for g in gaps), gaps)
        # The decimated pose is the full odometry's at the same stamp (the last published step).
        m = self.dec.last()
        same = [e for e in list(self.enc.msgs) if e.header.stamp == m.header.stamp]
        self.assertTrue(same)
        self.assertAlmostEqual(m.pose.pose.position.x, same[-1].pose.pose.position.x, delta=1e-9)
        self.assertAlmostEqual(m.pose.pose.position.y, same[-1].pose.pose.position.y, delta=1e-9)
        self.assertAlmostEqual(rospy.get_param('/odometry_decimated/publish_rate'), 20.0)

    def test_2_slip_gyro_vs_encoders(self):
        """Encoders say straight, the gyro says 0.5 rad/s: gyrodometry turns, encoders don't."""
        self.reset()
        n0, e0 = self.gyro.count(), self.enc.count()
        for i in range(100):
            # Every third step has no new imu sample: the latest one is held.
            self.send(20, 20, 0.5, imu_count=0 if i % 3 == 2 else 2)
        self.wait_for(self.gyro, n0 + 100)
        self.wait_for(self.enc, e0 + 100)
        dist = 100 * 20 * M_PER_TICK
        x, y, th = self.pose(self.enc)
        self.assertAlmostEqual(x, dist, delta=1e-6)
        self.assertAlmostEqual(y, 0.0, delta=1e-6)
        self.assertAlmostEqual(th, 0.0, delta=1e-6)
        x, y, th = self.pose(self.gyro)
        self.assertAlmostEqual(th, 0.5, delta=0.03)
        # A 0.5 rad arc of length dist: chord dist*sinc(0.25) along heading 0.25.
        chord = dist * math.sin(0.25) / 0.25
        self.assertAlmostEqual(x, chord * math.cos(0.25), delta=0.005)
        self.assertAlmostEqual(y, chord * math.sin(0.25), delta=0.005)
        m = self.gyro.last()
        self.assertEqual(m.header.frame_id, 'odom')
        self.assertEqual(m.child_frame_id, 'base_link')
        self.assertAlmostEqual(m.twist.twist.linear.x, 20 * M_PER_TICK / 0.01, delta=1e-4)
        self.assertAlmostEqual(m.twist.twist.angular.z, 0.5, delta=0.05)
        self.assertGreater(m.pose.covariance[0], 0.0)
        self.assertGreater(m.pose.covariance[35], 0.0)
        self.assertGreater(m.twist.covariance[0], 0.0)
        # Only the gyrodometry instance broadcasts tf, and it carries its pose.
        rospy.sleep(0.2)
        with self.tf_lock:
            tfs = [t for t in self.tf_children if t[1] == 'base_link']
        self.assertTrue(tfs, 'no odom -> base_link tf')
        self.assertTrue(all(t[0] == 'odom' for t in tfs))
        self.assertAlmostEqual(tfs[-1][3], th, delta=1e-6)
        self.assertTrue(all(abs(t[3]) > 1e-3 or abs(t[2]) < 0.02 for t in tfs),
                        'an encoder-only pose was broadcast on tf')

    def test_3_bad_input_and_drops(self):
        """NaN gyro, delta_time <= 0, out-of-order and dropped samples: handled, node alive."""
        self.reset()
        n0, e0 = self.gyro.count(), self.enc.count()
        # NaN gyro with a real turn in the encoders: encoders' heading is used (after
        # ~gyro_timeout, so no earlier valid sample is held).
        type(self).stamp += 0.3
        for _ in range(50):
            self.send(10, 14, float('nan'))
        self.wait_for(self.gyro, n0 + 50)
        expect_th = 50 * 4 * M_PER_TICK / TRACK
        self.assertAlmostEqual(self.pose(self.gyro)[2], expect_th, delta=1e-6)
        # The diagnostics count the NaN samples and say so.
        t_nan = rospy.get_time()
        deadline = t_nan + 4.0
        got = None
        while got is None and rospy.get_time() < deadline:
            for a in list(self.diag):
                for st in a.status:
                    v = {kv.key: kv.value for kv in st.values}
                    if st.name.split(':')[0].strip('/') == 'odometry' and int(v.get('imu samples not finite', 0)) >= 100 \
                            and st.level == DiagnosticStatus.WARN and 'imu samples rejected' in st.message:
                        got = v
            rospy.sleep(0.1)
        self.assertIsNotNone(got, 'no diagnostics WARN counting the NaN imu samples')
        self.assertGreater(int(got['steps']), 50)
        # delta_time 0 and negative: skipped (no odometry message for them).
        n1 = self.gyro.count()
        self.send(0, 0, 0.0, dt=0.0, stamp_step=0.01)
        self.send(0, 0, 0.0, dt=-0.01, stamp_step=0.01)
        rospy.sleep(0.3)
        self.assertEqual(self.gyro.count(), n1)
        # Out of order: a stamp before the previous one is skipped.
        type(self).stamp -= 0.5
        w = WheelState()
        w.header.stamp = rospy.Time.from_sec(type(self).stamp)
        w.ticks = [self.ticks[0] + 1000, self.ticks[1] + 1000]
        w.delta_ticks = [1000, 1000]
        w.delta_time = 0.01
        self.wheel_pub.publish(w)
        type(self).stamp += 0.5
        rospy.sleep(0.3)
        self.assertEqual(self.gyro.count(), n1)
        # Drop 5 samples of straight driving: recovered from the cumulative ticks.
        x_before = self.pose(self.enc)[0]
        th_before = self.pose(self.enc)[2]
        e1 = self.enc.count()
        for _ in range(5):
            self.send(20, 20, 0.0, publish=False)
        self.send(20, 20, 0.0)
        self.wait_for(self.enc, e1 + 1)
        moved = self.pose(self.enc)[0] - x_before
        self.assertAlmostEqual(moved, 6 * 20 * M_PER_TICK * math.cos(th_before), delta=1e-6)
        # Still alive and integrating.
        e2 = self.enc.count()
        self.send(20, 20, 0.0)
        self.wait_for(self.enc, e2 + 1)
        self.assertGreater(self.enc.count(), e0)

    def test_4_reset_service(self):
        self.reset(1.0, 2.0, 0.3)
        e0 = self.enc.count()
        self.send(100, 100, 0.0)
        self.wait_for(self.enc, e0 + 1)
        x, y, th = self.pose(self.enc)
        d = 100 * M_PER_TICK
        self.assertAlmostEqual(x, 1.0 + d * math.cos(0.3), delta=1e-6)
        self.assertAlmostEqual(y, 2.0 + d * math.sin(0.3), delta=1e-6)
        self.assertAlmostEqual(th, 0.3, delta=1e-6)
        self.assertLess(self.enc.last().pose.covariance[0], 1e-6)
        res = rospy.ServiceProxy('reset_odometry', ResetOdometry)(float('nan'), 0, 0)
        self.assertFalse(res.success)

    def test_5_imu_after_wheel_state(self):
        """The imu samples of a step arrive after its wheel_state: still paired by stamp."""
        self.reset()
        n0 = self.gyro.count()
        cls = type(self)
        # A different rate in every step, so pairing a step with its neighbour's samples shows.
        for i in range(40):
            t0 = cls.stamp
            cls.stamp += 0.01
            cls.ticks = [cls.ticks[0] + 20, cls.ticks[1] + 20]
            w = WheelState()
            w.header.stamp = rospy.Time.from_sec(cls.stamp)
            w.ticks = list(cls.ticks)
            w.delta_ticks = [20, 20]
            w.delta_time = 0.01
            self.wheel_pub.publish(w)
            rospy.sleep(0.003)
            for k in (1, 2):
                imu = Imu()
                imu.header.stamp = rospy.Time.from_sec(t0 + 0.005 * k)
                imu.angular_velocity.z = 0.5 + 0.05 * i
                self.imu_pub.publish(imu)
            rospy.sleep(0.003)
        self.wait_for(self.gyro, n0 + 40)
        expected = sum(0.01 * (0.5 + 0.05 * i) for i in range(40))  # 0.59 rad
        # Pairing by arrival (each step with the previous step's samples) would give ~0.57.
        self.assertAlmostEqual(self.pose(self.gyro)[2], expected, delta=0.004)

    def test_6_time_jump_back_restarts(self):
        """A wheel_state 5 s in the past (a bag looping): the odometry restarts at the origin."""
        self.reset(1.0, 1.0, 1.0)
        for _ in range(3):
            self.send(20, 20, 0.0)
        e0 = self.enc.count()
        type(self).stamp -= 5.0
        self.send(20, 20, 0.0)
        self.wait_for(self.enc, e0 + 1)
        x, y, th = self.pose(self.enc)
        self.assertAlmostEqual(x, 20 * M_PER_TICK, delta=1e-6)
        self.assertAlmostEqual(y, 0.0, delta=1e-6)
        self.assertAlmostEqual(th, 0.0, delta=1e-6)


if __name__ == '__main__':
    rostest.rosrun('mbot_firmware_bridge', 'odometry_node', OdometryNodeTest)
