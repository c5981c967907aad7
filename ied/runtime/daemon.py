"""One IED process around its node (ied.runtime.node): the link, the event loop, the log.

Both daemons, `ied relay` and `ied grid`, are this runner with their own node and what is
theirs alone plugged in: the relay's at-rest reader and status socket, the grid's paced
sample schedule. The runner owns what they share: logging set up and the link opened in
that order, SIGTERM and SIGINT stopping the loop, every output's frames sent before its
records are logged (a trip never waits for its log line), a "running" line once the node
has started and a "stopped" line after everything is closed, also when the loop fails.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping
from functools import partial
from typing import Any, Protocol

from structlog.typing import FilteringBoundLogger

from ied.link.base import Link
from ied.runtime.logging import DeferredRecords, configure, get_logger
from ied.runtime.loop import Loop, TimerOwner
from ied.runtime.node import Node, NodeOutput


class Timer(TimerOwner, Protocol):
    """A schedule of the daemon's own, in place of polling the node at its deadline."""

    def fire(self, now: float) -> None: ...


class Daemon:
    """A node's process: `run` serves it on the link until the loop stops. A command makes
    the daemon, builds its node (on `link.mac`, from `loop.clock()`), adds what only it
    needs (`closing`, `loop.add_reader`) and runs it."""

    def __init__(self, link: Link, log: FilteringBoundLogger, *, running: str, stopped: str,
                 clock: Callable[[], float] = time.monotonic,
                 utc: Callable[[], float] = time.time) -> None:
        """`running` and `stopped` name the lifecycle lines (ied.runtime.log_events)."""
        self.link = link
        self.log = log
        self.utc = utc
        self.loop = Loop(clock=clock)
        self.loop.install_signal_handlers()
        self.records = DeferredRecords(log, clock=clock)  # due on the clock the loop reads
        self._running_event = running
        self._stopped_event = stopped
        self._closers: list[Callable[[], None]] = []

    @classmethod
    def open(cls, open_link: Callable[[], Link], *, running: str, stopped: str,
             clock: Callable[[], float] = time.monotonic, **bindings: object) -> Daemon:
        """Logging set up with `bindings` on every record, then the link opened."""
        configure()
        log = get_logger(**bindings)
        return cls(open_link(), log, running=running, stopped=stopped, clock=clock)

    def closing(self, close: Callable[[], None]) -> None:
        """Call `close` when the daemon stops, before the link closes; the last added is
        called first."""
        self._closers.append(close)

    def emit(self, out: NodeOutput) -> None:
        self.link.send_all(out.frames)  # the frames first: a trip never waits for its log line
        add = self.records.add
        for record in out.records():
            add(*record)

    def receive_waiting(self, node: Node, now: float) -> bool:
        """Every frame waiting on the link through the node, at one clock reading; whether
        there was one (the loop then asks the timers for their deadlines again)."""
        received = False
        while (frame := self.link.recv(0)) is not None:
            self.emit(node.receive(frame, now, self.utc()))
            received = True
        return received

    def run(self, node: Node, *, running: Mapping[str, Any],
            stopped: Callable[[float], Mapping[str, Any]],
            reader: Callable[[float], bool | None] | None = None,
            timer: Timer | None = None) -> int:
        """Start the node and log the running line with `running`; serve until SIGTERM,
        SIGINT or `loop.stop()`; then write the records left, close, and log the stopped
        line with `stopped(seconds served)`. `reader` takes the link's frames in place of
        `receive_waiting`, `timer` the node's deadlines in place of `node.poll`."""
        loop = self.loop
        loop.add_reader(self.link.fileno(), reader or partial(self.receive_waiting, node))
        if timer is None:
            loop.add_timer(node, lambda now: self.emit(node.poll(now, self.utc())))
        else:
            loop.add_timer(timer, timer.fire)
        loop.add_timer(self.records, self.records.flush)
        self.emit(node.start(loop.clock(), self.utc()))
        self.log.info(self._running_event, **running)
        started = time.monotonic()
        try:
            loop.run()
        finally:
            self.records.flush()
            for close in reversed(self._closers):
                close()
            self.link.close()
            self.log.info(self._stopped_event, **stopped(time.monotonic() - started))
        return 0
