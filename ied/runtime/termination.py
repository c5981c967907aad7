"""SIGTERM as an exit that unwinds the stack, as Ctrl-C does, and the moments both wait for.

By default SIGTERM ends a process on the spot, so a `ied fleet` stopped by `kill` or
`timeout` would leave its relays, its capture and its namespaces behind; unwound, the Lab's
cleanup runs. A process spawn must not be cut in two, though: an exit raised between the
fork and Popen's return leaves a child nobody knows of (Popen does not stop it), and a
KeyboardInterrupt there does the same. So the Lab spawns inside `deferred()`, and a SIGTERM
or Ctrl-C that comes meanwhile exits once the child is on the Lab's list. Daemons replace
the handlers with their loop's own stop (ied.runtime.loop).
"""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Iterator
from types import FrameType

_deferring = 0               # depth of deferred() blocks now running
_pending: int | None = None  # a signal that came during one, to act on at its end


def _exit(signum: int) -> None:
    if signum == signal.SIGINT:
        raise KeyboardInterrupt
    raise SystemExit(128 + signum)


def _on_signal(signum: int, _frame: FrameType | None) -> None:
    global _pending
    if _deferring:
        _pending = signum
        return
    _exit(signum)


@contextlib.contextmanager
def sigterm_unwinds() -> Iterator[None]:
    """SIGTERM raises SystemExit(143) in the main thread while this block runs, and SIGINT
    KeyboardInterrupt as Python's own handler does, both held off by deferred(); the previous
    handlers come back afterwards. A SIGINT the process was started ignoring (a background
    job) stays ignored."""
    if threading.current_thread() is not threading.main_thread():
        yield  # only the main thread may set handlers; the caller's stay
        return
    previous = {signal.SIGTERM: signal.signal(signal.SIGTERM, _on_signal)}
    if signal.getsignal(signal.SIGINT) is signal.default_int_handler:
        previous[signal.SIGINT] = signal.signal(signal.SIGINT, _on_signal)
    try:
        yield
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)


@contextlib.contextmanager
def deferred() -> Iterator[None]:
    """A SIGTERM or SIGINT during this block exits at its end, not inside it (see the
    module)."""
    global _deferring, _pending
    _deferring += 1
    try:
        yield
    finally:
        _deferring -= 1
        # also when the block raised: the signal is not lost, nor raised by a later block
        if not _deferring and _pending is not None:
            signum, _pending = _pending, None
            _exit(signum)
