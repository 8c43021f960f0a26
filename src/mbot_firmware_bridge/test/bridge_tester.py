#!/usr/bin/env python3
"""rostest of mbot_bridge_node against the pty firmware emulator (mbot_firmware_emulator):
telemetry in, commands out, clamping, NaN rejection, watchdog stop, TIMESYNC rate, services,
garbage on the line, reconnect after the device vanishes; in host mode the wheel controller."""
import math
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import Twist
from mbot_msgs.msg import WheelPwm, WheelState
from mbot_msgs.srv import ResetOdometry
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import Imu
from std_srvs.srv import Trigger

from mbot_common import yaw_from_quaternion
from mbot_firmware_emulator import FirmwareEmulator

R = 0.04185
B = 0.07786


class Recorder:
    def __init__(self, topic, cls):
        self.lock = threading.Lock()
        self.msgs = []  # (monotonic time, msg)
        rospy.Subscriber(topic, cls, self.cb, queue_size=2000)

    def cb(self, m):
        with self.lock:
            self.msgs.append((time.monotonic(), m))

    def since(self, t):
        with self.lock:
            return [m for (tm, m) in self.msgs if tm >= t]


class BridgeTestBase(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.mode = rospy.get_param('~mode')
        cls.emu = FirmwareEmulator(rospy.get_param('~port'), rate=100.0)
        cls.wheel = Recorder('wheel_state', WheelState)
        cls.imu = Recorder('imu', Imu)
        cls.odom = Recorder('firmware_odom', Odometry)
        cls.logs = Recorder('/rosout', Log)
        cls.cmd_pub = rospy.Publisher('cmd_vel', Twist, queue_size=10)
        cls.pwm_pub = rospy.Publisher('motor_pwm_cmd', WheelPwm, queue_size=10)
        if cls.mode == 'host':
            cls.emu.motor_tau = 0.05
        cls.emu.start()
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline and not (
                cls.wheel.since(0) and cls.cmd_pub.get_num_connections() > 0
                and cls.pwm_pub.get_num_connections() > 0):
            time.sleep(0.05)

    @classmethod
    def tearDownClass(cls):
        cls.emu.stop()

    def twist(self, v, w):
        t = Twist()
        t.linear.x = v
        t.angular.z = w
        self.cmd_pub.publish(t)

    def wait_cmd(self, name, since, timeout=1.0, pred=lambda f: True):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            got = [c for c in self.emu.commands(name, since) if pred(c[2])]
            if got:
                return got
            time.sleep(0.005)
        self.fail('no %s received by the emulator' % name)



class FirmwareModeTest(BridgeTestBase):
    def test_1_telemetry_in(self):
        self.emu.speed_override = (5.0, -3.0)  # slots: left forward, right (mirrored) forward
        time.sleep(1.0)
        t0 = time.monotonic()
        time.sleep(0.5)
        ws = self.wheel.since(t0)
        self.assertGreater(len(ws), 30, 'wheel_state rate too low')
        with self.emu.lock:
            sent = {(f[1], f[2], f[4], f[5]) for (_, n, f) in self.emu.sent_log if n == 'ENCODERS'}
        for w in ws:
            # Forward convention: the right wheel's counts and speed are negated.
            self.assertIn((w.ticks[0], -w.ticks[1], w.delta_ticks[0], -w.delta_ticks[1]), sent)
            self.assertAlmostEqual(w.velocity[0], 5.0, places=4)
            self.assertAlmostEqual(w.velocity[1], 3.0, places=4)
            self.assertAlmostEqual(w.delta_time, 0.01, places=6)
        self.assertGreater(ws[-1].ticks[1], 0)  # right wheel forward: positive counts
        imus = self.imu.since(t0)
        self.assertGreater(len(imus), 30)
        wz = R * (-5.0 + 3.0) / (2 * B)  # left faster: clockwise
        for m in imus:
            self.assertEqual(m.header.frame_id, 'imu_link')
            self.assertAlmostEqual(m.angular_velocity.z, wz, places=5)
            self.assertAlmostEqual(m.angular_velocity.x, 0.001, places=6)
            self.assertAlmostEqual(m.linear_acceleration.z, 9.81, places=5)
            self.assertAlmostEqual(m.angular_velocity_covariance[0], 1e-5)
            self.assertAlmostEqual(m.linear_acceleration_covariance[8], 1e-3)
            q = m.orientation
            self.assertAlmostEqual(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w, 1.0, places=5)
        q = imus[-1].orientation
        yaw = yaw_from_quaternion(q)
        od = self.odom.since(t0)
        self.assertTrue(od, 'no firmware_odom')
        self.assertEqual(od[-1].header.frame_id, 'odom')
        self.assertEqual(od[-1].child_frame_id, 'base_link')
        self.assertAlmostEqual(od[-1].twist.twist.angular.z, wz, places=5)
        self.assertAlmostEqual(od[-1].twist.twist.linear.x, R * (5.0 + 3.0) / 2, places=5)
        oq = od[-1].pose.pose.orientation
        self.assertLess(abs(yaw_from_quaternion(oq) - yaw), 0.05)
        self.emu.speed_override = None

    def test_2_commands_out_and_watchdog(self):
        t = time.monotonic()
        self.twist(0.2, 0.5)
        f = self.wait_cmd('VEL_CMD', t, pred=lambda f: abs(f[1] - 0.2) < 1e-6)[0][2]
        self.assertAlmostEqual(f[1], 0.2, places=6)
        self.assertAlmostEqual(f[2], 0.0, places=6)
        self.assertAlmostEqual(f[3], 0.5, places=6)
        # Clamping to max_linear 0.8 m/s, max_angular 4.0 rad/s.
        t = time.monotonic()
        self.twist(5.0, -10.0)
        f = self.wait_cmd('VEL_CMD', t, pred=lambda f: f[1] > 0.5)[0][2]
        self.assertAlmostEqual(f[1], 0.8, places=6)
        self.assertAlmostEqual(f[3], -4.0, places=6)
        # NaN/Inf are rejected: nothing but finite commands reach the firmware.
        t = time.monotonic()
        self.twist(float('nan'), 0.0)
        self.twist(0.1, float('inf'))
        time.sleep(0.2)
        for c in self.emu.commands('VEL_CMD', t):
            self.assertTrue(all(math.isfinite(x) for x in c[2][1:]))
            self.assertFalse(abs(c[2][1] - 0.1) < 1e-6, 'a command with Inf was sent')
        # Drive at 20 Hz for 1 s, then go silent: the bridge must stop within ~cmd_timeout.
        for _ in range(20):
            self.twist(0.3, 0.0)
            last = time.monotonic()
            time.sleep(0.05)
        stop = self.wait_cmd('VEL_CMD', last, timeout=1.5,
                             pred=lambda f: f[1] == 0.0 and f[3] == 0.0)[0][0]
        delay = stop - last
        rospy.loginfo('watchdog stop %.3f s after the last cmd_vel', delay)
        self.assertGreater(delay, 0.45)
        self.assertLess(delay, 0.6)
        time.sleep(0.1)
        self.assertEqual(self.emu.speed, [0.0, 0.0])
        # TIMESYNC at 10 Hz keeps the firmware's watchdog fed.
        t = time.monotonic()
        time.sleep(2.0)
        n = len(self.emu.commands('TIMESYNC', t))
        self.assertGreaterEqual(n, 16)
        self.assertLessEqual(n, 24)
        self.assertTrue(self.emu.link_alive())

    def test_3_pwm_and_services(self):
        t = time.monotonic()
        m = WheelPwm()
        m.pwm = [0.3, 0.4]
        self.pwm_pub.publish(m)
        f = self.wait_cmd('MOTOR_PWM_CMD', t, pred=lambda f: f[1] != 0.0)[0][2]
        self.assertAlmostEqual(f[1], 0.3, places=6)
        self.assertAlmostEqual(f[2], -0.4, places=6)  # right motor mirrored
        # PWM mode times out too: zero PWM, not a VEL_CMD.
        stop = self.wait_cmd('MOTOR_PWM_CMD', t, timeout=1.5,
                             pred=lambda f: f[1] == 0.0 and f[2] == 0.0)
        self.assertTrue(stop)
        t = time.monotonic()
        res = rospy.ServiceProxy('reset_encoders', Trigger)()
        self.assertTrue(res.success, res.message)
        self.wait_cmd('ENCODERS_RESET', t)
        res = rospy.ServiceProxy('reset_odometry', ResetOdometry)(1.0, 2.0, 0.5)
        self.assertTrue(res.success, res.message)
        f = self.wait_cmd('ODOMETRY_RESET', t)[0][2]
        self.assertAlmostEqual(f[1], 1.0, places=6)
        self.assertAlmostEqual(f[2], 2.0, places=6)
        self.assertAlmostEqual(f[3], 0.5, places=6)

    def test_4_garbage_does_not_stop_telemetry(self):
        self.emu.speed_override = (2.0, -2.0)
        self.emu.garbage_probability = 0.5
        time.sleep(0.3)
        t0 = time.monotonic()
        time.sleep(2.0)
        self.emu.garbage_probability = 0.0
        ws = self.wheel.since(t0)
        self.assertGreater(self.emu.garbage_bytes, 1000)
        self.assertGreater(len(ws), 160, 'valid telemetry lost among the garbage')
        for w in ws:
            self.assertAlmostEqual(w.velocity[0], 2.0, places=4)
            self.assertAlmostEqual(w.velocity[1], 2.0, places=4)
        time.sleep(1.5)  # stats_period 1 s: the rejection counters are logged
        stats = [m.msg for m in self.logs.since(t0) if 'serial stats' in m.msg]
        self.assertTrue(stats, 'no serial stats log line')
        rejected = int(stats[-1].split('rejected ')[1].split(' ')[0])
        self.assertGreater(rejected, 0)
        self.emu.speed_override = None

    def test_5_reconnect(self):
        self.emu.vanish()
        time.sleep(1.5)
        t_gone = time.monotonic()
        time.sleep(1.0)
        self.assertEqual(len(self.wheel.since(t_gone)), 0)
        self.emu.appear()
        t_back = time.monotonic()
        deadline = t_back + 5.0
        while time.monotonic() < deadline and len(self.wheel.since(t_back)) < 10:
            time.sleep(0.05)
        self.assertGreaterEqual(len(self.wheel.since(t_back)), 10, 'no telemetry after reconnect')
        first = min(tm for (tm, _) in self.wheel.msgs if tm >= t_back)
        rospy.loginfo('telemetry back %.2f s after the device reappeared', first - t_back)
        self.assertLess(first - t_back, 2.0)
        t = time.monotonic()
        self.twist(0.1, 0.0)
        self.wait_cmd('VEL_CMD', t, pred=lambda f: abs(f[1] - 0.1) < 1e-6)



class HostModeTest(BridgeTestBase):
    def test_6_host_mode_wheel_controller(self):
        t = time.monotonic()
        end = t + 2.5
        while time.monotonic() < end:
            self.twist(0.2, 0.0)
            last = time.monotonic()
            time.sleep(0.05)
        self.assertFalse(self.emu.commands('VEL_CMD', t), 'host mode sent VEL_CMD')
        pwm = self.emu.commands('MOTOR_PWM_CMD', t)
        self.assertGreater(len(pwm), 100)  # one per ENCODERS frame
        self.assertGreater(pwm[-1][2][1], 0.05)
        self.assertLess(pwm[-1][2][2], -0.05)  # right motor mirrored
        target = 0.2 / R
        wl, wr = self.emu.speed
        self.assertAlmostEqual(wl, target, delta=0.1 * target)
        self.assertAlmostEqual(-wr, target, delta=0.1 * target)
        ws = self.wheel.since(last - 0.2)
        self.assertAlmostEqual(ws[-1].command_velocity[0], target, delta=0.2 * target)
        stop = self.wait_cmd('MOTOR_PWM_CMD', last, timeout=1.5,
                             pred=lambda f: f[1] == 0.0 and f[2] == 0.0)[0][0]
        self.assertLess(stop - last, 0.6)
        self.assertGreater(stop - last, 0.45)


if __name__ == '__main__':
    rospy.init_node('bridge_tester')
    mode = rospy.get_param('~mode')
    rostest.rosrun('mbot_firmware_bridge', 'bridge_tester_' + mode,
                   HostModeTest if mode == 'host' else FirmwareModeTest)
