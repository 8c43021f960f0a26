"""Firmware emulator: a pty whose slave is symlinked to a path, streaming telemetry at a fixed
rate while its 1 s watchdog is fed by TIMESYNC, and recording every command it receives."""
import math
import os
import random
import select
import struct
import threading
import time
import tty

from mbot_common import quaternion_from_yaw, wrap_angle

# topic id -> (name, struct format of the payload, little-endian, packed)
TOPICS = {
    201: ('TIMESYNC', '<q'),
    210: ('ODOMETRY', '<qfff'),
    211: ('ODOMETRY_RESET', '<qfff'),
    214: ('VEL_CMD', '<qfff'),
    220: ('IMU', '<q' + 'f' * 17),
    221: ('ENCODERS', '<qqqqiiii'),
    222: ('ENCODERS_RESET', '<qqqqiiii'),
    223: ('ANALOG_IN', '<qhhhhffff'),
    230: ('MOTOR_PWM_CMD', '<qfff'),
    231: ('MOTOR_VEL_CMD', '<qfff'),
    232: ('MOTOR_VEL', '<qfff'),
    233: ('MOTOR_PWM', '<qfff'),
    234: ('VEL', '<qfff'),
}
ID = {name: tid for tid, (name, _) in TOPICS.items()}


def checksum(data):
    return (255 - (sum(data) % 256)) & 0xFF


def encode_frame(topic, *fields):
    payload = struct.pack(TOPICS[topic][1], *fields)
    length = struct.pack('<H', len(payload))
    body = struct.pack('<H', topic) + payload
    return b'\xff\xfe' + length + bytes([checksum(length)]) + body + bytes([checksum(body)])


class FrameParser:
    """Byte-wise frame parser (resynchronises at the byte after a failed 0xFF)."""

    def __init__(self):
        self.buf = bytearray()
        self.rejected = 0

    def feed(self, data):
        self.buf.extend(data)
        out = []
        while True:
            start = self.buf.find(b'\xff')
            if start < 0:
                self.buf.clear()
                return out
            del self.buf[:start]
            if len(self.buf) < 7:
                return out
            length = self.buf[2] | (self.buf[3] << 8)
            topic = self.buf[5] | (self.buf[6] << 8)
            ok = (self.buf[1] == 0xFE and checksum(self.buf[2:4]) == self.buf[4]
                  and topic in TOPICS and struct.calcsize(TOPICS[topic][1]) == length)
            if not ok:
                self.rejected += 1
                del self.buf[:1]
                continue
            if len(self.buf) < 8 + length:
                return out
            if checksum(self.buf[5:7 + length]) != self.buf[7 + length]:
                self.rejected += 1
                del self.buf[:1]
                continue
            out.append((topic, struct.unpack(TOPICS[topic][1], bytes(self.buf[7:7 + length]))))
            del self.buf[:8 + length]


class FirmwareEmulator:
    """The firmware side of the link. Wheel quantities are per motor slot (0 left, 1 right) in
    the firmware's own signs: the right motor is mirrored, so driving forward turns slot 1
    backwards (negative speed, negative counts, negative duty).

    Slot 2 is a forklift lift (a DC gear motor on a lead screw, its encoder on channel 3),
    driven in PWM mode only: a first-order motor whose steady speed is proportional to the duty
    beyond a dead band, integrated into the height in counts, stopped hard at 0 (bottom) and at
    `lift_top` counts. `lift_motor_sign` / `lift_encoder_sign` (+-1) model its wiring: the duty
    that drives it up, the count direction when it goes up."""

    def __init__(self, link, rate=100.0, ticks_per_rev=3744, wheel_radius=0.04185,
                 base_radius=0.07786, watchdog=1.0, seed=1):
        self.link = link
        self.rate = rate
        self.ticks_per_rev = ticks_per_rev
        self.r = wheel_radius
        self.b = base_radius
        self.watchdog = watchdog
        self.rng = random.Random(seed)
        self.lock = threading.Lock()
        self.received = []           # (monotonic time, topic name, fields)
        self.garbage_probability = 0.0
        self.garbage_bytes = 0
        self.frames_sent = 0
        self.sent_log = []           # (monotonic time, topic name, fields) of ENCODERS and IMU
        self.mode = 'pwm'
        self.pwm = [0.0, 0.0]        # applied duty per slot
        self.speed = [0.0, 0.0]      # slot speeds [rad/s]
        self.speed_override = None   # fixed slot speeds for telemetry tests
        self.motor_tau = 0.0         # first-order lag of the motors [s]
        # Motor line per slot: speed = (|duty| - intercept) / slope in the direction of duty.
        self.slope = [0.065, 0.065]
        self.intercept = [0.05, 0.05]
        self.twist_cmd = (0.0, 0.0)
        self.ticks = [0.0, 0.0]
        # The lift (slot 2); the defaults are the forklift interface's: lead screw 1e-5 m/count,
        # 0.1 m/s at duty 1, time constant 0.05 s, dead band 0.03, travel 0.10 m.
        self.lift_duty = 0.0           # applied slot-2 duty (firmware sign)
        self.lift_duty_received = []   # (monotonic time, slot-2 duty) of every MOTOR_PWM_CMD
        self.lift_speed_per_duty = 10000.0  # [counts/s] at duty 1, beyond the dead band
        self.lift_dead_band = 0.03     # [duty]
        self.lift_tau = 0.05           # [s]
        self.lift_top = 10000.0        # [counts] top stop (the bottom stop is 0)
        self.lift_motor_sign = 1       # firmware duty sign that drives the lift up
        self.lift_encoder_sign = 1     # firmware count direction when the lift goes up
        self.lift_height = 0.0         # [counts above the bottom stop]
        self.lift_speed = 0.0          # [counts/s], up positive
        self.lift_ticks = 0.0          # encoder channel 3 (firmware sign)
        self.pose = [0.0, 0.0, 0.0]
        self.utime = 0
        self.last_timesync = None
        self.master = None
        self.slave = None
        self.running = False
        self.thread = None

    # ---- link -----------------------------------------------------------------------------
    def appear(self):
        master, slave = os.openpty()
        tty.setraw(slave)
        os.set_blocking(master, False)
        name = os.ttyname(slave)
        if os.path.lexists(self.link):
            os.unlink(self.link)
        os.symlink(name, self.link)
        with self.lock:
            self.master, self.slave = master, slave
            self.parser = FrameParser()

    def vanish(self):
        """The device disappears: the pty is closed and the symlink removed."""
        with self.lock:
            master, slave = self.master, self.slave
            self.master = self.slave = None
            self.last_timesync = None
        if os.path.lexists(self.link):
            os.unlink(self.link)
        for fd in (master, slave):
            if fd is not None:
                os.close(fd)

    def start(self):
        self.appear()
        self.running = True
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def stop(self):
        self.running = False
        if self.thread:
            self.thread.join(2.0)
        self.vanish()

    # ---- queries --------------------------------------------------------------------------
    def commands(self, name=None, since=0.0):
        with self.lock:
            return [c for c in self.received if (name is None or c[1] == name) and c[0] >= since]

    def link_alive(self):
        with self.lock:
            return self._alive(time.monotonic())

    def _alive(self, now):
        return self.last_timesync is not None and now - self.last_timesync <= self.watchdog

    # ---- firmware loop --------------------------------------------------------------------
    def _handle(self, now, topic, fields):
        name = TOPICS[topic][0]
        self.received.append((now, name, fields))
        if name == 'TIMESYNC':
            self.last_timesync = now
        elif name == 'MOTOR_PWM_CMD':
            self.mode = 'pwm'
            self.pwm = [max(-1.0, min(1.0, fields[1])), max(-1.0, min(1.0, fields[2]))]
            self.lift_duty = max(-1.0, min(1.0, fields[3]))
            self.lift_duty_received.append((now, fields[3]))
        elif name == 'VEL_CMD':
            self.mode = 'vel'
            self.twist_cmd = (fields[1], fields[3])
        elif name == 'ODOMETRY_RESET':
            self.pose = [fields[1], fields[2], fields[3]]
        elif name == 'ENCODERS_RESET':
            self.ticks = [float(fields[1]), float(fields[2])]
            self.lift_ticks = float(fields[3])

    def _speed_for_duty(self, i, duty):
        if abs(duty) <= self.intercept[i]:
            return 0.0
        return math.copysign((abs(duty) - self.intercept[i]) / self.slope[i], duty)

    def _step_lift(self, dt):
        """One step of the lift; returns the change of encoder channel 3 (firmware sign)."""
        d = self.lift_motor_sign * self.lift_duty  # up positive
        if abs(d) <= self.lift_dead_band:
            target = 0.0
        else:
            target = (d - math.copysign(self.lift_dead_band, d)) * self.lift_speed_per_duty
        a = 1.0 if self.lift_tau <= 0 else 1.0 - math.exp(-dt / self.lift_tau)
        self.lift_speed += a * (target - self.lift_speed)
        before = self.lift_height
        self.lift_height += self.lift_speed * dt
        if self.lift_height <= 0.0:
            self.lift_height = 0.0
            self.lift_speed = max(0.0, self.lift_speed)
        if self.lift_height >= self.lift_top:
            self.lift_height = self.lift_top
            self.lift_speed = min(0.0, self.lift_speed)
        before_ticks = int(math.floor(self.lift_ticks))
        self.lift_ticks += self.lift_encoder_sign * (self.lift_height - before)
        return int(math.floor(self.lift_ticks)) - before_ticks

    def _step(self, now, dt):
        alive = self._alive(now)
        if not alive:
            self.pwm = [0.0, 0.0]
            self.twist_cmd = (0.0, 0.0)
            self.lift_duty = 0.0
        if self.mode != 'pwm':
            self.lift_duty = 0.0  # the velocity modes control the wheels only
        lift_delta = self._step_lift(dt)
        if self.mode == 'vel':
            vx, wz = self.twist_cmd
            target = [(vx - self.b * wz) / self.r, (-vx - self.b * wz) / self.r]
            self.pwm = [0.0, 0.0]
        else:
            target = [self._speed_for_duty(i, self.pwm[i]) for i in range(2)]
        if self.speed_override is not None:
            target = list(self.speed_override)
        a = 1.0 if self.motor_tau <= 0 else 1.0 - math.exp(-dt / self.motor_tau)
        self.speed = [s + a * (t - s) for s, t in zip(self.speed, target)]
        before = [int(math.floor(t)) for t in self.ticks]
        self.ticks = [t + s * dt * self.ticks_per_rev / (2 * math.pi)
                      for t, s in zip(self.ticks, self.speed)]
        after = [int(math.floor(t)) for t in self.ticks]
        delta = [after[0] - before[0], after[1] - before[1]]
        wl, wr = self.speed
        vx = self.r * (wl - wr) / 2
        wz = self.r * (-wl - wr) / (2 * self.b)
        th = self.pose[2]
        self.pose = [self.pose[0] + vx * dt * math.cos(th), self.pose[1] + vx * dt * math.sin(th),
                     wrap_angle(th + wz * dt)]
        self.utime += int(dt * 1e6)
        if not alive:
            return b''
        th = self.pose[2]
        qx, qy, qz, qw = quaternion_from_yaw(th)
        quat = (qw, qx, qy, qz)  # the firmware's order: w, x, y, z
        frames = [
            ('ENCODERS', (self.utime, after[0], after[1], int(math.floor(self.lift_ticks)), delta[0], delta[1],
                          lift_delta, int(dt * 1e6))),
            ('IMU', (self.utime, 0.001, -0.002, wz, 0.05, -0.03, 9.81, 20.0, 5.0, -40.0,
                     0.0, 0.0, th) + quat + (30.0,)),
            ('MOTOR_VEL', (self.utime, wl, wr, 0.0)),
            ('MOTOR_PWM', (self.utime, self.pwm[0], self.pwm[1], self.lift_duty)),
            ('ODOMETRY', (self.utime, self.pose[0], self.pose[1], self.pose[2])),
            ('VEL', (self.utime, vx, 0.0, wz)),
            ('ANALOG_IN', (self.utime, 100, 200, 300, 400, 0.1, 0.2, 0.3, 11.1)),
        ]
        out = bytearray()
        for name, fields in frames:
            if self.rng.random() < self.garbage_probability:
                n = self.rng.randint(1, 40)
                out += bytes(self.rng.choice((0xFF, 0xFE, self.rng.randrange(256))) for _ in range(n))
                self.garbage_bytes += n
            out += encode_frame(ID[name], *fields)
            self.frames_sent += 1
            if name in ('ENCODERS', 'IMU', 'MOTOR_VEL'):
                self.sent_log.append((now, name, fields))
        return bytes(out)

    def _run(self):
        period = 1.0 / self.rate
        next_t = time.monotonic()
        while self.running:
            now = time.monotonic()
            with self.lock:
                master = self.master
                if master is not None:
                    try:
                        while select.select([master], [], [], 0)[0]:
                            data = os.read(master, 4096)
                            if not data:
                                break
                            for topic, fields in self.parser.feed(data):
                                self._handle(now, topic, fields)
                    except OSError:
                        pass  # nobody has the slave open yet
                out = self._step(now, period)
                if master is not None and out:
                    try:
                        os.write(master, out)
                    except OSError:
                        pass
            next_t += period
            time.sleep(max(0.0, next_t - time.monotonic()))
