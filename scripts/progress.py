"""Progress of a long job on stderr: which step runs, k of N, and the time since the job began,
repeated at least once a minute while a step runs, so that a synthesis of two hours is never
silent for longer than that.

    p = Progress("synth cv32 pipe", 3)
    with p.step("yosys generic"):   # "synth cv32 pipe: step 1 of 3 (yosys generic), 0 s"
        ...                         # then the same line with the new time every minute
    p.done()                        # "synth cv32 pipe: done in 4 min 10 s"
"""
import sys
import threading
import time

EVERY = 60.0  # seconds between two lines of one step: the longest silence allowed


def elapsed(seconds):
    """A duration as people read it: "12 s", "4 min 10 s", "1 h 2 min"."""
    s = int(seconds)
    if s < 60:
        return f"{s} s"
    if s < 3600:
        return f"{s // 60} min {s % 60} s"
    return f"{s // 3600} h {s % 3600 // 60} min"


_LOCK = threading.Lock()


def say(line, stream=None):
    """One whole line on stderr (or stream), never mixed with another thread's."""
    with _LOCK:
        f = stream or sys.stderr
        f.write(line + "\n")
        f.flush()


class Progress:
    def __init__(self, label, total, every=EVERY, stream=None):
        self.label, self.total, self.every, self.stream = label, total, every, stream
        self.k, self.t0 = 0, time.monotonic()

    def time(self):
        return elapsed(time.monotonic() - self.t0)

    def say(self, text):
        say(f"{self.label}: {text}, {self.time()}", self.stream)

    def step(self, what, beat=True):
        """A context manager for the next step: its line now and, with beat, every `every` seconds
        until the block ends (a step whose inner job reports itself needs no beat of its own)."""
        self.k += 1
        return _Step(self, f"step {self.k} of {self.total} ({what})", beat)

    def done(self, what="done"):
        say(f"{self.label}: {what} in {self.time()}", self.stream)


class _Step:
    def __init__(self, p, text, beat):
        self.p, self.text, self.beat = p, text, beat
        self.stop = threading.Event()
        self.thread = None

    def __enter__(self):
        self.p.say(self.text)
        if self.beat:
            self.thread = threading.Thread(target=self._beat, daemon=True)
            self.thread.start()
        return self

    def _beat(self):
        while not self.stop.wait(self.p.every):
            self.p.say(self.text)

    def __exit__(self, *exc):
        self.stop.set()
        if self.thread:
            self.thread.join()
        return False
