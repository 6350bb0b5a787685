"""A progress bar on a terminal, and nothing at all anywhere else.

Written here rather than taken from a package: it is a dozen lines, and a bar must never
reach a pipe, a log or a JSON consumer, so it draws only when its stream is a terminal.
"""

from __future__ import annotations

import sys
import time
from typing import TextIO


class ProgressBar:
    """``advance(k)`` after every k cases; ``close()`` ends the line.

    Parameters
    ----------
    total:
        How many cases the run has.
    stream:
        Where to draw (standard error by default).
    enabled:
        Force the bar on or off; by default it is on only when ``stream`` is a terminal.
    """

    width = 30
    interval = 0.1

    def __init__(self, total: int, stream: TextIO | None = None,
                 enabled: bool | None = None) -> None:
        self.total = max(total, 0)
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = self._is_tty() if enabled is None else enabled
        self.done = 0
        self._start = time.monotonic()
        self._drawn = 0.0

    def _is_tty(self) -> bool:
        isatty = getattr(self.stream, "isatty", None)
        return bool(isatty and isatty())

    def advance(self, count: int = 1) -> None:
        self.done = min(self.total, self.done + count)
        now = time.monotonic()
        if self.enabled and (now - self._drawn >= self.interval or self.done == self.total):
            self._drawn = now
            self._draw(now)

    def _draw(self, now: float) -> None:
        filled = self.width * self.done // self.total if self.total else self.width
        rate = self.done / max(now - self._start, 1e-9)
        self.stream.write(f"\r[{'#' * filled}{'.' * (self.width - filled)}] "
                          f"{self.done}/{self.total} cases, {rate:.1f}/s")
        self.stream.flush()

    def close(self) -> None:
        if self.enabled:
            self.stream.write("\n")
            self.stream.flush()

    def __enter__(self) -> ProgressBar:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
