"""Ctrl-C that leaves consistent state behind.

:func:`sigint_guard` installs a SIGINT handler for the duration of long work (training, scoring):
outside a critical section Ctrl-C raises :class:`KeyboardInterrupt` at once; inside one
(``with guard.critical(): …`` around state updates and file writes) it is held until the section
ends. Workers ignore SIGINT (:func:`ignore_sigint`) and are stopped by their parent, so one
Ctrl-C in a terminal does not also kill them mid-write.
"""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Iterator


class Interrupted(Exception):
    """Long work stopped at a safe point on Ctrl-C; ``saved`` says what was kept."""

    def __init__(self, saved: str) -> None:
        super().__init__(saved)
        self.saved = saved


class _Guard:
    def __init__(self) -> None:
        self.depth = 0
        self.pending = False

    @contextlib.contextmanager
    def critical(self) -> Iterator[None]:
        """Hold Ctrl-C until the block ends (then raise it)."""
        self.depth += 1
        try:
            yield
        finally:
            self.depth -= 1
        if self.depth == 0 and self.pending:
            self.pending = False
            raise KeyboardInterrupt

    def _handle(self, signum, frame) -> None:
        if self.depth:
            self.pending = True
        else:
            raise KeyboardInterrupt


@contextlib.contextmanager
def sigint_guard() -> Iterator[_Guard]:
    """A guard whose critical sections hold Ctrl-C (a no-op off the main thread)."""
    guard = _Guard()
    if threading.current_thread() is not threading.main_thread():
        yield guard
        return
    previous = signal.signal(signal.SIGINT, guard._handle)
    try:
        yield guard
    finally:
        signal.signal(signal.SIGINT, previous)


def ignore_sigint() -> None:
    """In a worker process: leave Ctrl-C to the parent, which stops the workers itself."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
