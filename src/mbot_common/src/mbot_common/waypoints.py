"""Waypoint lists from parameters: [[x, y], ...] or [[x, y, theta], ...]."""

import math


def parse_waypoints(value, dims=2, name="waypoints"):
    """A non-empty list of [x, y] (dims=2) or [x, y, theta] (dims=3) numbers -> list of tuples.

    Raises ValueError naming the parameter and the bad element: not a list, wrong length,
    non-numeric or non-finite coordinate.
    """
    shape = "[x, y]" if dims == 2 else "[x, y, theta]"
    if not isinstance(value, (list, tuple)) or not value:
        raise ValueError("%s must be a non-empty list of %s" % (name, shape))
    out = []
    for i, p in enumerate(value):
        if not isinstance(p, (list, tuple)) or len(p) != dims:
            raise ValueError("%s[%d] must be %s, got %r" % (name, i, shape, p))
        try:
            q = tuple(float(c) for c in p)
        except (TypeError, ValueError):
            raise ValueError("%s[%d] has a non-numeric coordinate: %r" % (name, i, p)) from None
        if not all(math.isfinite(c) for c in q):
            raise ValueError("%s[%d] is not finite: %r" % (name, i, p))
        out.append(q)
    return out


def square_waypoints(side, laps, clockwise=False, x0=0.0, y0=0.0):
    """The corners of a `side` x `side` square from (x0, y0) back to it, `laps` times (the start
    itself not included). Counter-clockwise (forward, then left) unless `clockwise`."""
    s = -side if clockwise else side
    lap = [(x0 + side, y0), (x0 + side, y0 + s), (x0, y0 + s), (x0, y0)]
    return lap * laps
