"""The progress line of a batch of runs, as `leggo suite` and `leggo
campaign` print it (apps/leggo/progress_display.cpp): done / total,
elapsed, ETA at the pace so far, runs per minute. Used by the tools that
run batches themselves (fault_matrix.py, fault_phases.py)."""
import math
import time


def clock(seconds):
    """'0:07', '12:05', '1:02:03'; '--:--' when not known."""
    if seconds is None or not math.isfinite(seconds) or seconds < 0 or seconds > 360000:
        return "--:--"
    s = int(round(seconds))
    return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}" if s >= 3600 else f"{s // 60}:{s % 60:02d}"


class Batch:
    def __init__(self, total, quiet=False):
        self.total, self.quiet, self.start = total, quiet, time.monotonic()

    def figures(self, done):
        elapsed = time.monotonic() - self.start
        eta = elapsed * (self.total - done) / done if done > 0 else None
        rate = 60.0 * done / elapsed if elapsed >= 1.0 else 0.0
        return f"elapsed {clock(elapsed)}  ETA {clock(eta)}  {rate:.1f} runs/min"

    def say(self, done, what, every=1):
        """'[k/N] WHAT   (elapsed …, ETA …, … runs/min)' for every `every`-th run and the last."""
        if not self.quiet and (done % every == 0 or done == self.total):
            print(f"[{done}/{self.total}] {what}   ({self.figures(done)})", flush=True)
