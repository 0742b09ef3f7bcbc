"""Terminal progress for long commands: named steps with their times, or silence (--quiet).

Steps that run in worker processes overlap: each prints its line when it finishes, with its
own compute time, and on a terminal a status line below the finished ones names the steps
still running.
"""

from __future__ import annotations

import contextlib
import shutil
import sys
import time
from typing import Iterator, Sequence, TextIO

_CLEAR_LINE = "\r\033[K"  # carriage return, erase to the end of the line (ANSI)


class Progress:
    """Print ``[ 3/9] servo model ... 0.4 s`` lines to a stream (stderr by default).

    Parameters
    ----------
    total : int
        Number of steps announced.
    quiet : bool
        Print nothing.
    stream : text stream, optional
        Where to print (stderr by default); the status line of :meth:`running` is drawn only
        when it is a terminal.
    """

    def __init__(self, total: int, quiet: bool = False, stream: TextIO | None = None) -> None:
        self.total = total
        self.quiet = quiet
        self.stream = stream if stream is not None else sys.stderr
        self.done = 0
        self._status = ""
        isatty = getattr(self.stream, "isatty", None)
        self._terminal = bool(isatty and isatty())

    def _print(self, text: str, end: str = "\n") -> None:
        if self.quiet:
            return
        if self._status:
            print(_CLEAR_LINE, end="", file=self.stream)
        print(text, end=end, file=self.stream, flush=True)
        if self._status and end == "\n":
            print(self._status, end="", file=self.stream, flush=True)

    def note(self, text: str) -> None:
        """Print a line that is not a step."""
        self._print(text)

    @contextlib.contextmanager
    def step(self, name: str) -> Iterator[None]:
        """Announce a step run here, run the block, print its duration."""
        self.running(())
        self.done += 1
        t0 = time.perf_counter()
        self._print(f"[{self.done:2d}/{self.total}] {name} ...", end="")
        yield
        self._print(f" {time.perf_counter() - t0:.1f} s")

    def finished(self, name: str, seconds: float) -> None:
        """A step that ran elsewhere finished, after ``seconds`` of its own compute time."""
        self.done += 1
        self._print(f"[{self.done:2d}/{self.total}] {name} ... {seconds:.1f} s")

    def running(self, names: Sequence[str]) -> None:
        """Show the steps running now in the status line (terminals only; empty clears it)."""
        if self.quiet or not self._terminal:
            return
        width = shutil.get_terminal_size().columns - 1
        status = ("  running: " + "; ".join(names))[:width] if names else ""
        if status == self._status:
            return
        print(_CLEAR_LINE + status, end="", file=self.stream, flush=True)
        self._status = status
