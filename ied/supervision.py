"""Events and counters shared by the GOOSE and SV subscribers.

Every frame a subscriber looks at ends as one event: accepted, or rejected with a reason;
supervision adds events of its own (stale, restart, missed change, recovered). Each event is
counted by `kind:reason`, so nothing is dropped silently.
"""

from __future__ import annotations

from collections import Counter
from typing import NamedTuple


class Event(NamedTuple):
    kind: str        # accepted | rejected | stale | recovered | restart | missed-change | gap
    reason: str      # e.g. new-state, retransmission, duplicate, truncated, tal-expired
    stream: str | None  # gocbRef or svID; None when the frame could not be attributed
    time: float      # monotonic time the event was decided at
    detail: str = ""
    message: object = None  # the decoded frame for accepted events


class EventCounter:
    def __init__(self) -> None:
        self.counts: Counter[str] = Counter()

    def add(self, events: list[Event], event: Event) -> None:
        self.counts[f"{event.kind}:{event.reason}"] += 1
        events.append(event)


class FrameSubscriber:
    """What the GOOSE and SV subscribers share: counting, and cutting a whole Ethernet frame
    into (dst, src, rest) for their `receive_l2`, which also takes captures without a
    destination (Linux cooked)."""

    def __init__(self) -> None:
        self._counter = EventCounter()

    @property
    def counts(self) -> dict[str, int]:
        return dict(self._counter.counts)

    def receive_l2(self, dst: bytes | None, src: bytes | None, rest: bytes, now: float,
                   events: list[Event]) -> None:
        raise NotImplementedError

    def receive(self, frame: bytes, now: float) -> list[Event]:
        """Feed one Ethernet frame; get the events it causes."""
        events: list[Event] = []
        if len(frame) < 14:
            self._counter.add(events, Event("rejected", "truncated", None, now))
            return events
        self.receive_l2(frame[0:6], frame[6:12], frame[12:], now, events)
        return events
