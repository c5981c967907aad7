"""What an IED's core is to the code that drives it: a node without I/O, frames and the
time in, frames and log records out.

The relay's RelayNode and the grid-state publisher's GridNode both are one. The daemon
runner (ied.runtime.daemon) drives a node on a link and the wall clock; the in-memory fleet
(ied.fleet.memory) drives several on one hub and a model clock. Two clocks go in: `now`,
monotonic seconds for the communication's timers (retransmissions, TAL, stream loss), and
`utc`, POSIX seconds for the time a GOOSE message carries.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Protocol

from ied.runtime.log_events import LogRecord


class NodeOutput(Protocol):
    """What one input produced: the frames to send first, then the records to log."""

    frames: list[bytes]

    def records(self) -> Iterable[LogRecord]: ...


class Node(Protocol):
    def start(self, now: float, utc: float) -> NodeOutput:
        """The first frames, before any input (a status or condition GOOSE)."""
        ...

    def receive(self, frame: bytes, now: float, utc: float) -> NodeOutput: ...

    def poll(self, now: float, utc: float) -> NodeOutput:
        """What falls due by `now`; called at `next_deadline()` or later."""
        ...

    def next_deadline(self) -> float:
        """When `poll` has something to do, on the `now` clock (inf: nothing)."""
        ...
