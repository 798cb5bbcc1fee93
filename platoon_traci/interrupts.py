"""SIGINT and SIGTERM: end the work at a safe point, never in the middle of writing a file.

Inside ``handling_signals()`` either signal raises ``Interrupted`` at once (a
``KeyboardInterrupt``, so ``except Exception`` does not swallow it), except inside a
``deferred()`` block: there it is only recorded, the code polls ``requested()`` at its safe
points (the step loop, between two steps), finishes what must be whole (the output files) and
calls ``raise_if_requested()``. Outside ``handling_signals()`` (a library call, a worker
process) nothing changes: ``requested()`` stays False.

    with interrupts.handling_signals():
        ...                                  # a signal here raises Interrupted
        with interrupts.deferred():
            while not interrupts.requested():
                ...                          # one step
        with interrupts.deferred():
            write_outputs()                  # whole, whatever arrives meanwhile
        interrupts.raise_if_requested("after writing the partial outputs")
"""

from __future__ import annotations

import signal
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

SIGNALS = (signal.SIGINT, signal.SIGTERM)


class Interrupted(KeyboardInterrupt):
    """SIGINT or SIGTERM ended the work; ``exit_code`` is the shell's 128 + signal number."""

    def __init__(self, signal_number: int, detail: str = "") -> None:
        self.signal_number = signal_number
        self.detail = detail
        super().__init__(signal_number, detail)

    @property
    def signal_name(self) -> str:
        return signal.Signals(self.signal_number).name

    @property
    def exit_code(self) -> int:
        """130 for SIGINT, 143 for SIGTERM."""
        return 128 + self.signal_number

    def __str__(self) -> str:
        return f"interrupted by {self.signal_name}" + (f" {self.detail}" if self.detail else "")


@dataclass
class _State:
    handling: bool = False
    deferring: int = 0
    """Depth of the open ``deferred()`` blocks."""
    received: int | None = None
    """The first signal that arrived while handling."""


_state = _State()


def _handler(signal_number: int, _frame: object) -> None:
    if _state.received is None:
        _state.received = signal_number
    if not _state.deferring:
        raise Interrupted(signal_number)


@contextmanager
def handling_signals() -> Iterator[None]:
    """Turn SIGINT and SIGTERM into ``Interrupted`` within the block; restore the previous
    handlers after it. Only the main thread can install handlers: elsewhere, and when already
    handling, this changes nothing."""
    if _state.handling or threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {number: signal.getsignal(number) for number in SIGNALS}
    _state.handling, _state.deferring, _state.received = True, 0, None
    try:
        for number in SIGNALS:
            signal.signal(number, _handler)
        yield
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)
        _state.handling, _state.deferring, _state.received = False, 0, None


@contextmanager
def deferred() -> Iterator[None]:
    """A block that a signal does not interrupt: it is recorded for ``requested()``."""
    _state.deferring += 1
    try:
        yield
    finally:
        _state.deferring -= 1


def requested() -> bool:
    """True once SIGINT or SIGTERM arrived within ``handling_signals()``."""
    return _state.received is not None


def raise_if_requested(detail: str = "") -> None:
    """Raise ``Interrupted`` (with ``detail``, e.g. how far the work got) if a signal arrived."""
    if _state.received is not None:
        raise Interrupted(_state.received, detail)
