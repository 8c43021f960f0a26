"""A Python node's diagnostics: a diagnostic_updater.Updater on /diagnostics with one task,
force-updated every `period` wall seconds from a daemon thread (so a stopped or slow sim clock
does not stop the reports). `fill(stat)` is a diagnostic_updater task callback: it calls
stat.summary(level, message) and stat.add(key, value), and returns stat."""
import threading
import time

OK, WARN, ERROR = 0, 1, 2  # diagnostic_msgs/DiagnosticStatus levels


def start_diagnostics(task, fill, hardware_id="none", period=1.0):
    """The updater (keep it referenced); its thread ends with rospy's shutdown."""
    import diagnostic_updater
    import rospy

    updater = diagnostic_updater.Updater()
    updater.setHardwareID(hardware_id)
    updater.add(task, fill)

    def loop():
        while not rospy.is_shutdown():
            time.sleep(period)
            try:
                updater.force_update()
            except Exception as e:  # noqa: BLE001 - a failed publish must not kill the thread
                rospy.logwarn_throttle(10.0, "diagnostics %s: %s" % (task, e))

    threading.Thread(target=loop, name="diagnostics", daemon=True).start()
    return updater


def fill_from(summary):
    """A task callback from `summary()` -> (level, message, [(key, value), ...])."""
    def fill(stat):
        level, message, values = summary()
        stat.summary(level, message)
        for k, v in values:
            stat.add(k, str(v))
        return stat
    return fill


class StateReport:
    """What a node is doing, for its diagnostics: `set(message, level, **values)` replaces the
    state, `update(**values)` changes values only; `fill` is the task callback. Thread-safe;
    plain Python (tests without ROS)."""

    def __init__(self, message="starting", level=OK, **values):
        self._lock = threading.Lock()
        self._level, self._message, self._values = level, message, dict(values)

    def set(self, message, level=OK, **values):
        with self._lock:
            self._level, self._message = level, message
            self._values.update(values)

    def update(self, **values):
        with self._lock:
            self._values.update(values)

    def summary(self):
        """(level, message, [(key, value), ...] sorted by key)."""
        with self._lock:
            return self._level, self._message, sorted((k.replace("_", " "), str(v)) for k, v in self._values.items())

    def fill(self, stat):
        return fill_from(self.summary)(stat)
