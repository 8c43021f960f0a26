"""LatestFrameWorker without ROS: the newest frame wins, no frame is processed twice, an
exception does not end the worker, stop() is clean."""
import threading
import time

from mbot_vision.latest_frame import LatestFrameWorker


def wait_until(cond, timeout=5.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if cond():
            return True
        time.sleep(0.002)
    return False


def test_newest_frame_wins_and_none_is_processed_twice():
    seen = []
    gate = threading.Event()

    def process(frame):
        gate.wait(5.0)
        seen.append(frame)

    w = LatestFrameWorker(process).start()
    w.submit(0)
    assert wait_until(lambda: w.idle())  # frame 0 taken, blocked in process
    for k in range(1, 50):
        assert w.submit(k)  # never blocks although the worker is busy
    gate.set()
    assert wait_until(lambda: w.stats()["processed"] == 2)
    time.sleep(0.05)
    assert seen == [0, 49]
    s = w.stats()
    assert s == {"submitted": 50, "processed": 2, "dropped": 48, "errors": 0}
    assert w.stop()


def test_submit_does_not_wait_for_a_slow_process():
    w = LatestFrameWorker(lambda f: time.sleep(0.2)).start()
    t0 = time.monotonic()
    for k in range(100):
        w.submit(k)
    assert time.monotonic() - t0 < 0.1
    assert w.stop()


def test_every_frame_processed_once_when_the_worker_keeps_up():
    seen = []
    w = LatestFrameWorker(seen.append).start()
    for k in range(20):
        w.submit(k)
        assert wait_until(lambda: len(seen) == k + 1)
    assert seen == list(range(20))
    assert w.stop()


def test_an_exception_is_reported_and_the_worker_goes_on():
    errors, seen = [], []

    def process(frame):
        if frame == "bad":
            raise ValueError("corrupt")
        seen.append(frame)

    w = LatestFrameWorker(process, on_error=lambda e, f: errors.append((str(e), f))).start()
    w.submit("bad")
    assert wait_until(lambda: errors)
    w.submit("good")
    assert wait_until(lambda: seen == ["good"])
    assert errors == [("corrupt", "bad")] and w.stats()["errors"] == 1
    assert w.stop()


def test_stop_lets_the_frame_in_progress_finish_and_drops_the_waiting_one():
    started, seen = threading.Event(), []

    def process(frame):
        started.set()
        time.sleep(0.1)
        seen.append(frame)

    w = LatestFrameWorker(process).start()
    w.submit(1)
    assert started.wait(2.0)
    w.submit(2)
    assert w.stop(timeout=2.0)
    assert seen == [1] and not w.running
    assert w.submit(3) is False
