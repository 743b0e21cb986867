"""Campaign progress: a snapshot of the counts, and a one-line text bar that prints it."""

from __future__ import annotations

import sys
from dataclasses import dataclass
from typing import TextIO


@dataclass(frozen=True)
class CampaignProgress:
    """Counts of a campaign run. ``total`` = skipped + done + failed + running + queued.

    skipped: complete before this run started; done / failed: finished in this run; running:
    being computed on a worker; queued: waiting. elapsed_s is the time since the run started (s),
    eta_s the estimated time to finish (s, None until a case has finished).
    """

    total: int
    skipped: int
    done: int
    failed: int
    running: int
    queued: int
    elapsed_s: float
    eta_s: float | None

    @property
    def finished(self) -> int:
        """Cases with a result on disk: skipped + done + failed."""
        return self.skipped + self.done + self.failed


def estimate_eta(finished_now: int, remaining: int, elapsed_s: float) -> float | None:
    """Remaining time at the throughput so far (s), or None before the first case finishes."""
    if finished_now <= 0:
        return None
    return elapsed_s * remaining / finished_now


def _clock(seconds: float | None) -> str:
    if seconds is None:
        return "--:--:--"
    s = int(round(seconds))
    return f"{s // 3600:02d}:{s // 60 % 60:02d}:{s % 60:02d}"


class ProgressBar:
    """Prints a campaign's progress to a stream.

    On a terminal the line is redrawn in place; otherwise (a log file, a batch job) a line is
    printed only when a count changes.
    """

    def __init__(self, stream: TextIO | None = None, width: int = 30) -> None:
        self.stream = sys.stderr if stream is None else stream
        self.width = width
        self._last: tuple[int, ...] | None = None
        self._tty = bool(getattr(self.stream, "isatty", lambda: False)())

    def line(self, p: CampaignProgress) -> str:
        """The bar as text: ``[#####.....] 3/6 done, 1 failed, 2 running, ..., ETA 00:01:10``."""
        filled = round(self.width * p.finished / p.total) if p.total else self.width
        bar = "#" * filled + "." * (self.width - filled)
        skipped = f" ({p.skipped} already done)" if p.skipped else ""
        return (
            f"[{bar}] {p.skipped + p.done}/{p.total} done{skipped}, {p.failed} failed, "
            f"{p.running} running, {p.queued} queued, elapsed {_clock(p.elapsed_s)}, "
            f"ETA {_clock(p.eta_s)}"
        )

    def __call__(self, p: CampaignProgress) -> None:
        counts = (p.skipped, p.done, p.failed, p.running, p.queued)
        if self._tty:
            self.stream.write("\r" + self.line(p) + " ")
        elif counts != self._last:
            self.stream.write(self.line(p) + "\n")
        self._last = counts
        self.stream.flush()

    def close(self) -> None:
        if self._tty and self._last is not None:
            self.stream.write("\n")
            self.stream.flush()
