"""Frame health for the vision nodes' diagnostics (tag_detector_node, cone_detector_node,
camera_node): frames handled and skipped (by reason), detections, the rate since the last
report and the newest frame's age. `summary()` is plain Python (pytest without ROS); `fill()`
writes it into a diagnostic_updater status."""
import threading
import time

from mbot_common.diagnostics import ERROR, OK, WARN  # noqa: F401 (the levels, re-exported)


class FrameHealth:
    def __init__(self, what="frames", stale_after=2.0, clock=time.monotonic):
        self.what, self.stale_after, self.clock = what, stale_after, clock
        self.lock = threading.Lock()
        self.handled, self.detections = 0, 0
        self.skips = {}  # reason -> count
        self.last_frame = None
        self._last_report = None  # (time, handled, skipped total)

    def frame(self, detections=0):
        """One frame handled (published), with its detections."""
        with self.lock:
            self.handled += 1
            self.detections += detections
            self.last_frame = self.clock()

    def skipped(self, reason):
        """One frame skipped, and why (a short key: "bad image", "no camera_info", ...)."""
        with self.lock:
            self.skips[reason] = self.skips.get(reason, 0) + 1
            self.last_frame = self.clock()

    def summary(self):
        """(level, message, [(key, value)]) since the last call."""
        now = self.clock()
        with self.lock:
            skipped = sum(self.skips.values())
            prev = self._last_report
            self._last_report = (now, self.handled, skipped)
            dt = now - prev[0] if prev else 0.0
            new_handled = self.handled - prev[1] if prev else self.handled
            new_skipped = skipped - prev[2] if prev else skipped
            values = [("%s handled" % self.what, str(self.handled)),
                      ("%s per second" % self.what, "%.1f" % (new_handled / dt if dt > 0 else 0.0)),
                      ("detections", str(self.detections))]
            values += [("skipped: %s" % r, str(n)) for r, n in sorted(self.skips.items())]
            age = None if self.last_frame is None else now - self.last_frame
            values.append(("last frame age s", "-" if age is None else "%.2f" % age))
            if age is None:
                return WARN, "no %s yet" % self.what, values
            if age > self.stale_after:
                return WARN, "no %s for %.1f s" % (self.what, age), values
            if new_skipped > 0:
                worst = max(self.skips.items(), key=lambda kv: kv[1])[0]
                return WARN, "%d %s skipped since the last report (most: %s)" % (new_skipped, self.what, worst), values
            return OK, "ok", values

    def fill(self, stat):
        """diagnostic_updater task callback body."""
        level, message, values = self.summary()
        stat.summary(level, message)
        for k, v in values:
            stat.add(k, v)
        return stat


def start_diagnostics(task, health, hardware_id="camera", period=1.0):
    """mbot_common.diagnostics.start_diagnostics with one task filled from `health`."""
    from mbot_common.diagnostics import start_diagnostics as start
    return start(task, health.fill, hardware_id, period)
