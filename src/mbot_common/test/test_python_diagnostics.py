"""mbot_common.diagnostics without ROS: StateReport's summary and the task callback."""
import os
import sys
import threading

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "src"))

from mbot_common.diagnostics import ERROR, OK, WARN, StateReport, fill_from  # noqa: E402


class Stat:
    """The part of diagnostic_updater.DiagnosticStatusWrapper a task callback uses."""

    def __init__(self):
        self.level, self.message, self.values = None, None, []

    def summary(self, level, message):
        self.level, self.message = level, message

    def add(self, key, value):
        self.values.append((key, value))


def test_state_report_set_update_and_fill():
    r = StateReport()
    assert r.summary() == (OK, "starting", [])
    r.set("driving lap 1", lap=1, speed_m_s=0.25)
    r.update(lap=2)
    assert r.summary() == (OK, "driving lap 1", [("lap", "2"), ("speed m s", "0.25")])
    r.set("no tf map -> base_link", ERROR)
    st = r.fill(Stat())
    assert (st.level, st.message) == (ERROR, "no tf map -> base_link")
    assert ("lap", "2") in st.values  # values persist across set()


def test_fill_from_any_summary_and_threads():
    st = fill_from(lambda: (WARN, "late", [("age s", 1.5)]))(Stat())
    assert (st.level, st.message, st.values) == (WARN, "late", [("age s", "1.5")])
    r = StateReport()
    threads = [threading.Thread(target=lambda i=i: [r.update(n=i) for _ in range(200)]) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert r.summary()[2][0][0] == "n"
