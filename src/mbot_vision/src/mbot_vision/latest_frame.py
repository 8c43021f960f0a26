"""Process the newest frame in a worker thread; no ROS.

A camera callback must never block (detection in the message thread delays every other
callback of the node and makes the detections' positions wrong). `LatestFrameWorker` gives the
callback one cheap call, `submit(frame)`, that stores the frame in a one-slot mailbox (a newer
frame replaces an unprocessed older one, which counts as dropped) and returns; a daemon thread
takes the newest frame and calls `process(frame)`. No frame is processed twice; an exception in
`process` goes to `on_error(exc, frame)` (default: kept in `last_error`) and the worker goes on.

    worker = LatestFrameWorker(process, name="tag_detector")
    worker.start()
    ...  # in the subscriber callback:
    worker.submit(msg)
    ...
    worker.stop()   # wakes the thread, waits for the frame in progress, joins

`stats()` returns the counts (submitted, processed, dropped, errors).
"""
import threading


class LatestFrameWorker:
    """One-slot mailbox + worker thread (see the module doc)."""

    def __init__(self, process, name="latest_frame_worker", on_error=None):
        self._process = process
        self._on_error = on_error
        self._cond = threading.Condition()
        self._frame = None
        self._has_frame = False
        self._stopping = False
        self._thread = threading.Thread(target=self._run, name=name, daemon=True)
        self.submitted = 0
        self.processed = 0
        self.dropped = 0
        self.errors = 0
        self.last_error = None

    def start(self):
        self._thread.start()
        return self

    def submit(self, frame):
        """Store `frame` as the newest; never blocks on processing. False once stopped."""
        with self._cond:
            if self._stopping:
                return False
            if self._has_frame:
                self.dropped += 1
            self._frame = frame
            self._has_frame = True
            self.submitted += 1
            self._cond.notify()
        return True

    def stop(self, timeout=5.0):
        """Stop taking frames, let the frame in progress finish, join the thread. An unprocessed
        frame in the mailbox is dropped. True when the thread ended within `timeout`."""
        with self._cond:
            self._stopping = True
            if self._has_frame:
                self.dropped += 1
                self._frame, self._has_frame = None, False
            self._cond.notify_all()
        if self._thread.is_alive():
            self._thread.join(timeout)
        return not self._thread.is_alive()

    @property
    def running(self):
        return self._thread.is_alive()

    def idle(self):
        """True when no frame waits (the one in progress, if any, may still be running)."""
        with self._cond:
            return not self._has_frame

    def stats(self):
        with self._cond:
            return {"submitted": self.submitted, "processed": self.processed, "dropped": self.dropped,
                    "errors": self.errors}

    def _run(self):
        while True:
            with self._cond:
                while not self._has_frame and not self._stopping:
                    self._cond.wait()
                if self._stopping:
                    return
                frame, self._frame, self._has_frame = self._frame, None, False
            try:
                self._process(frame)
            except Exception as e:  # noqa: BLE001 (one bad frame must not end the worker)
                with self._cond:
                    self.errors += 1
                    self.last_error = e
                if self._on_error is not None:
                    try:
                        self._on_error(e, frame)
                    except Exception:  # noqa: BLE001
                        pass
            finally:
                with self._cond:
                    self.processed += 1
