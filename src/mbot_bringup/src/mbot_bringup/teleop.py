"""Keyboard teleoperation without ROS: keys -> a velocity command, and the hold-to-drive timing.

The keys (lower case; upper case drives at twice the speed):

        w               forward
    a   s   d           turn left / stop / turn right
        x               backward
    q e z c             forward-left / forward-right / backward-left / backward-right
    space               stop

A key drives while it is held: the terminal repeats a held key every ~30 ms after a first delay
of ~0.5 s, so a command lasts `key_timeout` (longer than that delay) after the last key event;
then one zero command is sent and nothing more until the next key. Publishing nothing while
idle lets other nodes (the planner's controller, a mission) drive the same `cmd_vel`.
"""
import math

# key -> (forward, turn) as multiples of the linear and angular speed
KEYS = {
    "w": (1.0, 0.0),
    "x": (-1.0, 0.0),
    "a": (0.0, 1.0),
    "d": (0.0, -1.0),
    "q": (1.0, 1.0),
    "e": (1.0, -1.0),
    "z": (-1.0, -1.0),  # backing left: the robot's rear swings left, as a car's reverse steering
    "c": (-1.0, 1.0),
    "s": (0.0, 0.0),
    " ": (0.0, 0.0),
}

HELP = """MBot keyboard teleop (hold a key to drive; Shift = double speed; Ctrl-C quits)
        w
    a   s   d      turn left / stop / turn right
        x          backward
    q e z c        diagonals, space stops"""


class TeleopError(ValueError):
    pass


def check_options(linear_speed, angular_speed, rate, key_timeout):
    """Raises TeleopError naming the first bad value."""
    for name, v in (("linear_speed", linear_speed), ("angular_speed", angular_speed), ("rate", rate),
                    ("key_timeout", key_timeout)):
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
            raise TeleopError("%s must be a finite number > 0, got %r" % (name, v))


def command_for_key(key, linear_speed, angular_speed):
    """(linear m/s, angular rad/s) for a key, or None for a key that is not a drive key."""
    if not key or len(key) != 1:
        return None
    scale = 2.0 if key.isupper() else 1.0
    k = KEYS.get(key.lower())
    if k is None:
        return None
    return (k[0] * linear_speed * scale, k[1] * angular_speed * scale)


class HoldToDrive:
    """The command to publish at each tick: the last key's command until `key_timeout` after it,
    then one zero, then nothing (None) until the next key."""

    def __init__(self, key_timeout):
        self.key_timeout = key_timeout
        self.command = None
        self.last_key_time = None
        self.stopped = True

    def key(self, command, now):
        self.command = command
        self.last_key_time = now
        self.stopped = command == (0.0, 0.0)
        return command

    def tick(self, now):
        """What to publish now: a (linear, angular) pair, or None for nothing."""
        if self.last_key_time is None:
            return None
        if now - self.last_key_time <= self.key_timeout and not self.stopped:
            return self.command
        if not self.stopped:
            self.stopped = True
            return (0.0, 0.0)
        return None
