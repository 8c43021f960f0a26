"""mbot_bringup.teleop without ROS: the key map, the option checks and the hold-to-drive timing."""
import pytest

from mbot_bringup.teleop import KEYS, HoldToDrive, TeleopError, check_options, command_for_key


def test_keys_drive_in_the_robot_convention():
    assert command_for_key("w", 0.2, 1.5) == (0.2, 0.0)
    assert command_for_key("x", 0.2, 1.5) == (-0.2, 0.0)
    assert command_for_key("a", 0.2, 1.5) == (0.0, 1.5)  # counter-clockwise: left (REP 103)
    assert command_for_key("d", 0.2, 1.5) == (0.0, -1.5)
    assert command_for_key("q", 0.2, 1.5) == (0.2, 1.5)
    assert command_for_key("s", 0.2, 1.5) == (0.0, 0.0)
    assert command_for_key(" ", 0.2, 1.5) == (0.0, 0.0)


def test_shift_doubles_and_other_keys_are_ignored():
    assert command_for_key("W", 0.2, 1.5) == (0.4, 0.0)
    assert command_for_key("D", 0.2, 1.5) == (0.0, -3.0)
    for k in ("k", "1", "", "ww", "\x1b"):
        assert command_for_key(k, 0.2, 1.5) is None
    assert set(KEYS) == set("wxadqezcs ")


def test_hold_to_drive_repeats_then_stops_once_then_stays_silent():
    h = HoldToDrive(0.6)
    assert h.tick(0.0) is None  # nothing before the first key
    assert h.key((0.2, 0.0), 1.0) == (0.2, 0.0)
    assert h.tick(1.3) == (0.2, 0.0)  # within the timeout: keep driving
    assert h.tick(1.59) == (0.2, 0.0)
    assert h.tick(1.65) == (0.0, 0.0)  # timed out: one stop
    assert h.tick(1.7) is None and h.tick(5.0) is None  # then silent: other nodes may drive
    assert h.key((0.0, 1.5), 6.0) == (0.0, 1.5)
    assert h.tick(6.5) == (0.0, 1.5)


def test_stop_key_is_sent_at_once_and_not_repeated():
    h = HoldToDrive(0.6)
    h.key((0.2, 0.0), 0.0)
    assert h.key((0.0, 0.0), 0.1) == (0.0, 0.0)
    assert h.stopped
    assert h.tick(0.2) is None


@pytest.mark.parametrize("bad", [dict(linear_speed=0.0), dict(angular_speed=-1.0), dict(rate=float("nan")),
                                 dict(key_timeout="1")])
def test_bad_options_name_the_parameter(bad):
    opts = dict(linear_speed=0.2, angular_speed=1.5, rate=20.0, key_timeout=0.6)
    opts.update(bad)
    with pytest.raises(TeleopError, match=list(bad)[0]):
        check_options(**opts)
