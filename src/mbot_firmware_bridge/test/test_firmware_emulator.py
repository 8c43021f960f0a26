"""Unit tests of the Python firmware emulator (no roscore): frame layout against the
specification, the parser's resynchronisation, the emulated kinematics and the watchdog, the
slot-2 lift model (speed, dead band, stops, wiring, modes)."""
import math
import os
import struct
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'src'))

from mbot_firmware_emulator import FirmwareEmulator, FrameParser, TOPICS, checksum, encode_frame  # noqa: E402


def test_payload_sizes_match_spec():
    sizes = {201: 8, 210: 20, 211: 20, 214: 20, 220: 76, 221: 48, 222: 48, 223: 32,
             230: 20, 231: 20, 232: 20, 233: 20, 234: 20}
    assert {t: struct.calcsize(fmt) for t, (_, fmt) in TOPICS.items()} == sizes


def test_frame_layout():
    f = encode_frame(201, 0x0102030405060708)
    assert f[:7] == bytes([0xFF, 0xFE, 8, 0, 255 - 8, 201, 0])
    assert f[7:15] == bytes([8, 7, 6, 5, 4, 3, 2, 1])
    assert f[15] == checksum(f[5:15])
    assert checksum(bytes([0xFF, 0xFF, 0x03])) == 254


def test_parser_resyncs_and_rejects():
    good = encode_frame(232, 1, 1.5, -2.5, 0.0)
    bad = bytearray(good)
    bad[10] ^= 0x10
    p = FrameParser()
    out = p.feed(b'\x00\xff' + bytes(bad) + good[:5])
    out += p.feed(good[5:])
    assert len(out) == 1 and out[0][0] == 232
    assert out[0][1][1] == 1.5 and out[0][1][2] == -2.5
    assert p.rejected >= 2


def test_emulator_kinematics_and_watchdog():
    link = os.path.join(tempfile.mkdtemp(), 'lcm')
    emu = FirmwareEmulator(link, rate=100.0)
    emu.start()
    try:
        fd = os.open(link, os.O_RDWR | os.O_NOCTTY)
        os.set_blocking(fd, False)
        # No TIMESYNC yet: nothing is published.
        time.sleep(0.2)
        try:
            assert os.read(fd, 4096) == b''
        except BlockingIOError:
            pass
        os.write(fd, encode_frame(201, 1) + encode_frame(214, 2, 0.2, 0.0, 0.5))
        parser = FrameParser()
        frames = []
        end = time.monotonic() + 0.5
        while time.monotonic() < end:
            try:
                frames += parser.feed(os.read(fd, 4096))
            except BlockingIOError:
                time.sleep(0.01)
        vel = [f for t, f in frames if t == 232]
        assert vel, 'no MOTOR_VEL'
        wl, wr = vel[-1][1], vel[-1][2]
        assert math.isclose(wl, (0.2 - 0.07786 * 0.5) / 0.04185, rel_tol=1e-5)
        assert math.isclose(wr, (-0.2 - 0.07786 * 0.5) / 0.04185, rel_tol=1e-5)  # mirrored
        assert [c[1] for c in emu.commands()][:2] == ['TIMESYNC', 'VEL_CMD']
        # The 1 s watchdog: without TIMESYNC the motors stop and telemetry ends.
        time.sleep(1.2)
        assert not emu.link_alive()
        assert emu.speed == [0.0, 0.0]
        os.close(fd)
    finally:
        emu.stop()
    assert not os.path.lexists(link)


def _stepped(emu, seconds, dt=0.01):
    """Runs the emulator's loop body without the pty; returns the ENCODERS frames' fields."""
    out = []
    for _ in range(int(round(seconds / dt))):
        emu.last_timesync = time.monotonic()  # the link is alive
        parser = FrameParser()
        out += [f for t, f in parser.feed(emu._step(time.monotonic(), dt)) if t == 221]
    return out


def _pwm_cmd(emu, slot2, left=0.0, right=0.0):
    emu._handle(time.monotonic(), 230, (0, left, right, slot2))


def test_lift_moves_with_slot2_duty_and_stops_at_both_ends():
    emu = FirmwareEmulator('/nonexistent', rate=100.0)
    _pwm_cmd(emu, 0.5, left=0.2)
    assert emu.lift_duty == 0.5 and emu.lift_duty_received[-1][1] == 0.5
    assert emu.pwm == [0.2, 0.0]  # the wheels' slots are unchanged by the lift
    enc = _stepped(emu, 1.0)
    # Steady speed (0.5 - 0.03) * 10000 counts/s after a 0.05 s lag: ~4700 - 235 counts in 1 s.
    ticks = enc[-1][3]
    assert 4300 < ticks < 4600, ticks
    assert sum(f[6] for f in enc) == ticks  # delta_ticks[2] adds up to ticks[2]
    assert all(f[6] >= 0 for f in enc)
    assert math.isclose(emu.lift_speed, 4700.0, rel_tol=1e-3)
    # Up to the top stop, and no further.
    _pwm_cmd(emu, 1.0)
    enc = _stepped(emu, 1.0)
    assert emu.lift_height == emu.lift_top == 10000.0
    assert enc[-1][3] == 10000 and enc[-1][6] == 0
    # Down to the bottom stop at 0 counts.
    _pwm_cmd(emu, -1.0)
    enc = _stepped(emu, 1.5)
    assert emu.lift_height == 0.0 and enc[-1][3] == 0 and enc[-1][6] == 0
    assert min(f[3] for f in enc) == 0


def test_lift_dead_band_wiring_and_modes():
    emu = FirmwareEmulator('/nonexistent', rate=100.0)
    _pwm_cmd(emu, 0.03)  # inside the dead band: no motion
    assert _stepped(emu, 0.5)[-1][3] == 0
    # Reversed motor and encoder wiring: a negative slot-2 duty lifts, the counts go negative.
    emu.lift_motor_sign = -1
    emu.lift_encoder_sign = -1
    _pwm_cmd(emu, -0.4)
    enc = _stepped(emu, 0.5)
    assert emu.lift_height > 1000 and enc[-1][3] < -1000
    assert enc[-1][3] == math.floor(-emu.lift_height)
    # A VEL_CMD switches to velocity mode, where slot 2 is not driven.
    emu._handle(time.monotonic(), 214, (0, 0.0, 0.0, 0.0))
    _stepped(emu, 0.5)
    assert emu.lift_duty == 0.0 and abs(emu.lift_speed) < 1.0
    # The firmware's watchdog stops the lift too.
    _pwm_cmd(emu, -0.4)
    emu.last_timesync = None
    emu._step(time.monotonic(), 0.01)
    assert emu.lift_duty == 0.0
    # ENCODERS_RESET sets channel 3 as well.
    emu._handle(time.monotonic(), 222, (0, 0, 0, 7, 0, 0, 0, 0))
    assert emu.lift_ticks == 7.0
