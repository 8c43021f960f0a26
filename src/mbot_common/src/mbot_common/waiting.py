"""Waiting for a bag to finish playing, in wall time (a bag's clock stops when it ends, so
sim-time sleeps would never return). No rospy: the caller passes what to count and when to stop."""

import time


def wait_until_quiet(count, quiet, wall_limit, stop=lambda: False, poll=0.5):
    """Waits until `count()` (e.g. the ground-truth messages received) has become > 0 and then not
    changed for `quiet` wall seconds. True then; False after `wall_limit` wall seconds or once
    `stop()` is true."""
    w0 = last_change = time.monotonic()
    last_n = 0
    while time.monotonic() - w0 < wall_limit and not stop():
        time.sleep(poll)
        n = count()
        if n != last_n:
            last_n, last_change = n, time.monotonic()
        elif n > 0 and time.monotonic() - last_change > quiet:
            return True
    return False
