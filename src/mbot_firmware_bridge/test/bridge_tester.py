#!/usr/bin/env python3
"""rostest of mbot_bridge_node against the pty firmware emulator (mbot_firmware_emulator):
telemetry in, commands out, clamping, NaN rejection, watchdog stop, TIMESYNC rate, services,
garbage on the line, reconnect after the device vanishes; in host mode the wheel controller.

The forklift lift (motor slot 2, encoder channel 3) against the emulator's lift model:

~mode lift_host (bridge_lift.test, lift polarities -1, the emulator's lift wired reversed the
same way): forklift/lift_pwm reaches slot 2 of MOTOR_PWM_CMD with the polarity and no cmd_vel,
the lift moves, forklift/lift_encoder reports it (up counts, duty echoed, stamps as
wheel_state); the watchdog zeroes the lift with a single command; beyond +-1 is clamped;
NaN/Inf are rejected without refreshing the watchdog and the node keeps running; the lift rides
along with the wheel controller and the open-loop motor_pwm_cmd.

~mode lift_firmware (bridge_lift_refused.test): lift_pwm sends no MOTOR_PWM_CMD (the emulator
stays in velocity mode), one throttled ERROR naming control_mode, lift_encoder.duty stays 0."""
import math
import threading
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import Twist
from mbot_msgs.msg import LiftEncoder, WheelPwm, WheelState
from mbot_msgs.srv import ResetOdometry
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import BatteryState, Imu
from std_msgs.msg import Float32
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
        cls.diag = Recorder('/diagnostics', DiagnosticArray)
        cls.battery = Recorder('battery_state', BatteryState)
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

    def wait_status(self, task, since, pred, timeout=4.0):
        """The first diagnostics status of `task` (name ending in ': task') after `since` for
        which pred(status, values dict) holds; fails after `timeout` s."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            for a in self.diag.since(since):
                for st in a.status:
                    if st.name.endswith(': ' + task) and pred(st, {kv.key: kv.value for kv in st.values}):
                        return st
            time.sleep(0.05)
        got = [(st.level, st.message) for a in self.diag.since(since) for st in a.status if st.name.endswith(task)]
        self.fail('no diagnostics %r as expected since %.1f s: %s' % (task, since, got[-3:]))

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
        # The battery (ANALOG_IN channel 3: the emulator sends 11.1 V) and the link's health.
        b = self.battery.since(0)
        self.assertTrue(b, 'no battery_state')
        self.assertAlmostEqual(b[-1].voltage, 11.1, places=4)
        self.wait_status('battery', t0, lambda st, v: st.level == DiagnosticStatus.OK and v['voltage'] == '11.10')
        self.wait_status('serial link', t0, lambda st, v: st.level == DiagnosticStatus.OK and
                         float(v['frames per second']) > 100.0 and v['connected'] == 'true')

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
        self.wait_status('serial link', t0, lambda st, v: st.level == DiagnosticStatus.WARN and 'rejected' in st.message
                         and float(v['rejected frames per second']) > 0.0)
        self.emu.speed_override = None

    def test_5_reconnect(self):
        self.emu.vanish()
        time.sleep(1.5)
        t_gone = time.monotonic()
        time.sleep(1.0)
        self.assertEqual(len(self.wheel.since(t_gone)), 0)
        self.wait_status('serial link', t_gone, lambda st, v: st.level == DiagnosticStatus.ERROR)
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


class LiftTestBase(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.emu = FirmwareEmulator(rospy.get_param('~port'), rate=100.0)
        cls.emu.motor_tau = 0.05
        if rospy.get_param('~mode') == 'lift_host':
            # The lift's motor and encoder wired reversed (the bridge has lift polarities -1).
            cls.emu.lift_motor_sign = -1
            cls.emu.lift_encoder_sign = -1
        cls.lift = Recorder('forklift/lift_encoder', LiftEncoder)
        cls.wheel = Recorder('wheel_state', WheelState)
        cls.logs = Recorder('/rosout', Log)
        cls.lift_pub = rospy.Publisher('forklift/lift_pwm', Float32, queue_size=10)
        cls.cmd_pub = rospy.Publisher('cmd_vel', Twist, queue_size=10)
        cls.pwm_pub = rospy.Publisher('motor_pwm_cmd', WheelPwm, queue_size=10)
        cls.emu.start()
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline and not (
                cls.lift.since(0) and cls.lift_pub.get_num_connections() > 0
                and cls.cmd_pub.get_num_connections() > 0 and cls.pwm_pub.get_num_connections() > 0):
            time.sleep(0.05)

    @classmethod
    def tearDownClass(cls):
        cls.emu.stop()

    def setUp(self):
        # The previous test's lift command has timed out (duty echoed 0, its zero command sent).
        deadline = time.monotonic() + 2.0
        while time.monotonic() < deadline:
            ms = self.lift.since(time.monotonic() - 0.05)
            if ms and ms[-1].duty == 0.0:
                break
            time.sleep(0.02)
        time.sleep(0.05)
        with self.emu.lock:  # the forks at the bottom
            self.emu.lift_height = 0.0
            self.emu.lift_speed = 0.0

    def drive_lift(self, duty, seconds, rate=50.0, twist=None):
        """Publishes `duty` (and the twist (v, w) if given) at `rate`; returns the time of the
        last message."""
        end = time.monotonic() + seconds
        last = time.monotonic()
        while time.monotonic() < end:
            self.lift_pub.publish(Float32(duty))
            if twist is not None:
                t = Twist()
                t.linear.x, t.angular.z = twist
                self.cmd_pub.publish(t)
            last = time.monotonic()
            time.sleep(1.0 / rate)
        return last

    def slot2(self, since):
        return [(tm, f[3]) for (tm, _, f) in self.emu.commands('MOTOR_PWM_CMD', since)]

    def wait_cmd(self, since, pred, timeout=1.5):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            got = [c for c in self.emu.commands('MOTOR_PWM_CMD', since) if pred(c[2])]
            if got:
                return got[0]
            time.sleep(0.005)
        self.fail('no matching MOTOR_PWM_CMD received by the emulator')

    def commands_after(self, since, pred):
        """The MOTOR_PWM_CMDs received after the first one since `since` that satisfies `pred`,
        in arrival order (frames read in one emulator step share a time stamp)."""
        cmds = self.emu.commands('MOTOR_PWM_CMD', since)
        first = next(i for i, c in enumerate(cmds) if pred(c[2]))
        return cmds[first + 1:]

    def log_lines(self, since, level, *words):
        return [m for m in self.logs.since(since) if m.level == level and all(w in m.msg for w in words)]


class LiftHostTest(LiftTestBase):
    def test_1_lift_pwm_reaches_slot2_and_the_lift_moves(self):
        t0 = time.monotonic()
        self.drive_lift(0.5, 1.2)
        t1 = time.monotonic()
        self.assertFalse(self.emu.commands('VEL_CMD', t0))
        cmds = self.emu.commands('MOTOR_PWM_CMD', t0)
        # With no cmd_vel, MOTOR_PWM_CMD still goes out at the control rate (100 Hz here).
        self.assertGreater(len(cmds), 80)
        for (_, _, f) in cmds:
            self.assertEqual((f[1], f[2]), (0.0, 0.0))     # wheels idle
            self.assertAlmostEqual(f[3], -0.5, places=6)   # lift motor polarity -1
        self.assertEqual(self.emu.mode, 'pwm')
        self.assertGreater(self.emu.lift_height, 3500)     # ~4700 counts/s for ~1.1 s
        # lift_encoder: the firmware's channel 3 times the encoder polarity (-1), up positive.
        msgs = [m for (tm, m) in self.lift.msgs if t0 + 0.2 <= tm <= t1 - 0.05]
        self.assertGreater(len(msgs), 60)
        with self.emu.lock:
            sent = {(f[3], f[6]) for (_, n, f) in self.emu.sent_log if n == 'ENCODERS'}
        for m in msgs:
            self.assertIn((-m.ticks, -m.delta_ticks), sent)
            self.assertAlmostEqual(m.duty, 0.5, places=6)  # the duty applied, up positive
            self.assertAlmostEqual(m.delta_time, 0.01, places=6)
        self.assertGreater(msgs[-1].ticks - msgs[0].ticks, 2500)
        self.assertGreater(sum(m.delta_ticks for m in msgs), 2500)
        self.assertTrue(all(m.delta_ticks >= 0 for m in msgs))
        # Stamped like wheel_state (the same host receive time, one pair per ENCODERS frame).
        wheel_stamps = {(w.header.stamp.secs, w.header.stamp.nsecs) for w in self.wheel.since(t0)}
        for m in msgs:
            self.assertIn((m.header.stamp.secs, m.header.stamp.nsecs), wheel_stamps)

    def test_2_watchdog_zeroes_the_lift_with_one_command(self):
        t0 = time.monotonic()
        last = self.drive_lift(0.4, 0.6)
        stop = self.wait_cmd(last, lambda f: f[3] == 0.0)[0]
        delay = stop - last
        rospy.loginfo('lift watchdog zero %.3f s after the last lift_pwm', delay)
        self.assertGreater(delay, 0.45)
        self.assertLess(delay, 0.6)
        driven = [d for (tm, d) in self.slot2(t0) if tm < stop]
        self.assertGreater(len(driven), 80)  # ~1.1 s of frames at 100 Hz up to the zero
        for d in driven:
            self.assertAlmostEqual(d, -0.4, places=6)
        time.sleep(0.6)
        # Wheels and lift both expired: the single zero command, nothing after it.
        zero = lambda f: f[1:] == (0.0, 0.0, 0.0)  # noqa: E731
        after = self.commands_after(last, zero)
        self.assertEqual(after, [])
        self.assertEqual(self.emu.lift_duty, 0.0)
        ms = self.lift.since(stop + 0.05)
        self.assertGreater(len(ms), 30)
        self.assertTrue(all(m.duty == 0.0 for m in ms))
        self.assertLessEqual(abs(ms[-1].ticks - ms[-20].ticks), 1)  # the lift has stopped
        self.assertTrue(self.log_lines(0, Log.WARN, 'forklift/lift_pwm', 'cmd_timeout'))  # throttled: 5 s

    def test_3_clamp_and_nan(self):
        t0 = time.monotonic()
        self.drive_lift(1.7, 0.4)
        cmds = self.slot2(t0)
        self.assertTrue(cmds)
        self.assertTrue(all(abs(d + 1.0) < 1e-6 for (_, d) in cmds), cmds[:3])  # clamped to 1, times -1
        self.assertAlmostEqual(self.lift.since(t0 + 0.2)[-1].duty, 1.0, places=6)
        self.assertTrue(self.log_lines(t0, Log.WARN, 'forklift/lift_pwm', 'clamped'))
        # A valid duty, then only NaN/Inf: nothing applied, the watchdog is not refreshed.
        last_valid = self.drive_lift(0.3, 0.3)
        t_nan = time.monotonic()
        end = t_nan + 1.0
        while time.monotonic() < end:
            self.lift_pub.publish(Float32(float('nan')))
            self.lift_pub.publish(Float32(float('inf')))
            time.sleep(0.02)
        for (_, d) in self.slot2(t0):
            self.assertTrue(math.isfinite(d))
        for (_, d) in self.slot2(t_nan):
            self.assertTrue(abs(d + 0.3) < 1e-6 or d == 0.0, d)  # the last valid duty, then 0
        stop = self.wait_cmd(last_valid, lambda f: f[3] == 0.0)[0]
        self.assertLess(stop - last_valid, 0.6, 'a NaN refreshed the lift watchdog')
        self.assertTrue(self.log_lines(t_nan, Log.WARN, 'forklift/lift_pwm', 'NaN'))
        # The node keeps running and accepts the next valid duty.
        t = time.monotonic()
        self.assertGreater(len(self.lift.since(t - 0.3)), 20)
        self.drive_lift(0.2, 0.3)
        self.assertTrue(any(abs(d + 0.2) < 1e-6 for (_, d) in self.slot2(t)))

    def test_4_lift_rides_with_the_wheels(self):
        # The wheel controller's MOTOR_PWM_CMD carries the lift in slot 2.
        t0 = time.monotonic()
        last_twist = self.drive_lift(0.3, 1.0, rate=20.0, twist=(0.2, 0.0))
        f = self.emu.commands('MOTOR_PWM_CMD', t0)[-1][2]
        self.assertGreater(f[1], 0.05)
        self.assertLess(f[2], -0.05)  # right motor mirrored
        self.assertAlmostEqual(f[3], -0.3, places=6)
        # cmd_vel stops, the lift goes on: the wheels are stopped, slot 2 keeps its duty.
        self.drive_lift(0.3, 1.0, rate=20.0)
        t_wheels_idle = last_twist + 0.7
        late = self.emu.commands('MOTOR_PWM_CMD', t_wheels_idle)
        self.assertGreater(len(late), 15)
        for (_, _, f) in late:
            self.assertEqual((f[1], f[2]), (0.0, 0.0))
            self.assertAlmostEqual(f[3], -0.3, places=6)
        # The open-loop path (motor_pwm_cmd) carries the current lift duty too.
        t = time.monotonic()
        m = WheelPwm()
        m.pwm = [0.3, 0.4]
        self.pwm_pub.publish(m)
        self.lift_pub.publish(Float32(0.3))
        f = self.wait_cmd(t, lambda f: f[1] != 0.0, timeout=1.0)[2]
        self.assertAlmostEqual(f[1], 0.3, places=6)
        self.assertAlmostEqual(f[2], -0.4, places=6)
        self.assertAlmostEqual(f[3], -0.3, places=6)
        # Everything stops with one zero command.
        zero = lambda f: f[1:] == (0.0, 0.0, 0.0)  # noqa: E731
        self.wait_cmd(t, zero, timeout=1.5)
        time.sleep(0.4)
        self.assertEqual(self.commands_after(t, zero), [])


class LiftRefusedTest(LiftTestBase):
    def test_1_lift_refused_in_firmware_mode(self):
        # Connected in firmware mode: the bridge's zero VEL_CMD put the emulator in velocity mode.
        self.assertEqual(self.emu.mode, 'vel')
        with self.emu.lock:
            self.emu.lift_ticks = 1234.0  # channel 3 is reported in firmware mode too
        t0 = time.monotonic()
        self.drive_lift(0.5, 1.5)
        time.sleep(0.2)
        self.assertEqual(self.emu.commands('MOTOR_PWM_CMD'), [], 'a lift command was sent as MOTOR_PWM_CMD')
        self.assertEqual(self.emu.mode, 'vel')
        self.assertEqual(self.emu.lift_height, 0.0)
        ms = self.lift.since(t0 + 0.1)
        self.assertGreater(len(ms), 100)
        for m in ms:
            self.assertEqual(m.duty, 0.0)
            self.assertEqual(m.ticks, 1234)
            self.assertEqual(m.delta_ticks, 0)
        errors = self.log_lines(t0, Log.ERROR, 'forklift/lift_pwm', 'refused', "control_mode is 'firmware'",
                                'control_mode:=host')
        self.assertEqual(len(errors), 1, 'expected one (throttled) ERROR, got %r' % [m.msg for m in errors])
        self.assertIn('PWM mode', errors[0].msg)
        # The wheels are unaffected: cmd_vel still goes out as VEL_CMD.
        t = time.monotonic()
        tw = Twist()
        tw.linear.x = 0.1
        self.cmd_pub.publish(tw)
        deadline = time.monotonic() + 1.0
        while time.monotonic() < deadline and not self.emu.commands('VEL_CMD', t):
            time.sleep(0.01)
        self.assertTrue([c for c in self.emu.commands('VEL_CMD', t) if abs(c[2][1] - 0.1) < 1e-6])
        self.assertEqual(self.emu.commands('MOTOR_PWM_CMD'), [])


TESTS = {'firmware': FirmwareModeTest, 'host': HostModeTest, 'lift_host': LiftHostTest,
         'lift_firmware': LiftRefusedTest}

if __name__ == '__main__':
    rospy.init_node('bridge_tester')
    mode = rospy.get_param('~mode')
    rostest.rosrun('mbot_firmware_bridge', 'bridge_tester_' + mode, TESTS[mode])
