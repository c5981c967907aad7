"""What the relay machine reports. Times are the machine's monotonic seconds: for a timer
that fired late, the time it was due, so results do not depend on the caller's latency."""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

from ied.protection.groups import GridCondition


class Rule(IntEnum):
    """The three instructions of section II.B; compares equal to 1, 2 and 3."""

    OPPOSITE_ADJACENT = 1   # fault on the own line: trip at once
    DOWNSTREAM = 2          # fault on a downstream line: trip after dt if still picked up
    PROTECTION_FAILURE = 3  # neither after the neighbour window: trip at once


@dataclass(frozen=True, slots=True)
class Pickup:
    time: float
    current: float
    group: int


@dataclass(frozen=True, slots=True)
class Drop:
    time: float
    current: float


@dataclass(frozen=True, slots=True)
class GroupChange:
    time: float
    previous: int
    group: int
    condition: GridCondition


@dataclass(frozen=True, slots=True)
class TripDelayed:
    """Rule 2 armed: the trip falls due at `deadline` unless the current drops first."""

    time: float
    deadline: float
    neighbours: tuple[str, ...]


@dataclass(frozen=True, slots=True)
class Trip:
    time: float
    rule: Rule
    current: float
    group: int
    neighbours: tuple[str, ...]  # the picked-up neighbours that decided it (none for rule 3)


Decision = Pickup | Drop | GroupChange | TripDelayed | Trip
