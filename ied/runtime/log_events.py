"""The log records other programs read, named once: the daemons write them, and the fleet's
report, its runner, the benches and the tests look for them by these names.

A record is a structlog event: a name (`event`) and its fields. A daemon says when it is
running and when it stopped (ied.runtime.daemon). A relay logs each protection decision (the
machine's own types, ied.protection.events, as `decision_record` writes them) and each
frame its supervision did not simply accept. The grid-state publisher logs fault inception,
each trip it received and each breaker it opened: the typed events below.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, dataclass
from functools import partial
from typing import Any, ClassVar, NamedTuple

from ied.protection import events as pe
from ied.supervision import WireEvent

RELAY_RUNNING = "relay running"
RELAY_STOPPED = "relay stopped"
RELAY_RESTARTED = "relay restarted"  # written by the fleet runner into the relay's log
RELAY_SILENT = "relay silent"        # a failed-silent window begins (ied.relay.silence)
RELAY_SPEAKING = "relay speaking"    # and ends
GRID_RUNNING = "grid running"
GRID_STOPPED = "grid stopped"
RELAYS_PACED_AGAIN = "relays running again: paced"  # the grid waits for them again
DECISION = "decision"          # a relay's protection decision; the field `decision` names it
SUPERVISION = "supervision"    # a frame a relay's subscribers did not accept, a stream stale
FAULT_INCEPTION = "fault inception"
TRIP_RECEIVED = "trip received"
BREAKER_OPEN = "breaker open"
CELL_STARTED = "cell started"  # a programme's scenario begins (ied.grid.programme)
CELL_ENDED = "cell ended"
IMPAIRMENT_RUNNING = "impairment running"  # the impairment stage (ied impair)
IMPAIRMENT_STOPPED = "impairment stopped"


class LogRecord(NamedTuple):
    """One record a node's output asks its daemon to write."""

    level: str                             # the logger's method: "info", "debug"
    event: str                             # one of the names above
    fields: Callable[[], dict[str, Any]]   # made when written, not on the frame path


@dataclass(frozen=True, slots=True)
class GridEvent:
    """What the grid-state publisher saw or did, at a sample of the model's clock."""

    name: ClassVar[str]
    model_time_s: float

    def record(self) -> LogRecord:
        return LogRecord("info", self.name, partial(asdict, self))


@dataclass(frozen=True, slots=True)
class FaultInception(GridEvent):
    name = FAULT_INCEPTION
    fault: str


@dataclass(frozen=True, slots=True)
class TripReceived(GridEvent):
    name = TRIP_RECEIVED
    relay: str
    opens_at_s: float  # model time the relay's breaker opens


@dataclass(frozen=True, slots=True)
class BreakerOpen(GridEvent):
    name = BREAKER_OPEN
    relay: str


@dataclass(frozen=True, slots=True)
class CellStarted(GridEvent):
    """A programme's scenario begins: its steady state is loaded, its fault scheduled."""

    name = CELL_STARTED
    cell: int
    scenario: str
    line_outages: tuple[str, ...]
    source_outages: tuple[str, ...]
    fault: str | None
    fault_inception_s: float | None   # model time


@dataclass(frozen=True, slots=True)
class CellEnded(GridEvent):
    """A programme's scenario is over: what it left open, and its wall time."""

    name = CELL_ENDED
    cell: int
    scenario: str
    breakers_open: tuple[str, ...]
    wall_time_s: float


def decision_record(event: pe.Decision) -> dict[str, Any]:
    """A decision's fields: its type's name as `decision`, the rule as a number."""
    record = {"decision": type(event).__name__, **asdict(event)}
    if isinstance(event, pe.Trip):
        record["rule"] = int(event.rule)
    if isinstance(event, pe.GroupChange):
        record["condition"] = event.condition.to_dict()
    return record


def supervision_record(event: WireEvent) -> dict[str, Any]:
    return {"kind": event.kind, "reason": event.reason, "stream": event.stream,
            "detail": event.detail or None}
