"""FrameHealth: counts, the rate since the last report, skips by reason, the levels."""
from mbot_vision.health import OK, WARN, FrameHealth


class Clock:
    def __init__(self):
        self.t = 100.0

    def __call__(self):
        return self.t


def test_levels_and_counts():
    c = Clock()
    h = FrameHealth("images", stale_after=2.0, clock=c)
    level, msg, _ = h.summary()
    assert (level, msg) == (WARN, "no images yet")
    for _ in range(10):
        h.frame(detections=2)
        c.t += 0.1
    level, msg, values = h.summary()
    v = dict(values)
    assert level == OK and v["images handled"] == "10" and v["detections"] == "20"
    c.t += 1.0
    h.frame()
    h.skipped("bad image")
    h.skipped("bad image")
    h.skipped("no camera_info")
    level, msg, values = h.summary()
    v = dict(values)
    assert level == WARN and "3 images skipped" in msg and "bad image" in msg
    assert v["skipped: bad image"] == "2" and v["images per second"] == "1.0"
    c.t += 0.5
    h.frame()
    assert h.summary()[0] == OK  # no new skips
    c.t += 3.0
    level, msg, _ = h.summary()
    assert level == WARN and msg.startswith("no images for 3.0 s")
