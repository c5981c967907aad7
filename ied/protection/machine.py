"""The Fig. 7 relay algorithm as a pure state machine; time is passed in (monotonic s).

A relay picks up on its forward (positive) current above the active group's pickup and then:
1. opposite adjacent relay picked up -> trip at once (fault on the own line);
2. a downstream same-direction relay and its partner at the far end of that line picked up
   -> fault downstream: trip after dt (eq. (1)) unless the current drops first;
3. neither within the neighbour window after pickup -> protection failure: trip at once.

The window is closed: a neighbour update fed at exactly its end still counts (feed inputs
of an instant before polling that instant). Rule 1 upgrades an armed rule 2. A neighbour
never heard from, or whose stream went stale, counts as not picked up. A new setting group
takes effect only while the relay is not picked up, so a grid-condition change during a
fault (breakers opening) cannot move the threshold under a running decision.

One exception, the downstream reset: when the grid condition reports both breakers of a
downstream line open while the relay is picked up but has not tripped, the fault it was
waiting on was cleared where rules 1-3 said it should be. The relay drops, takes the group
of the new condition, and picks up again only if its current exceeds that group's pickup.
Without it the current that follows a clearing (the post-fault load flow, with the PV
converters still blocked) would hold an armed rule 2 to its trip: what looks like "still
picked up" after dt is load, not the fault. A line with one breaker open is not cleared,
so the backup (rule 2 or 3) for a downstream relay or breaker that failed still runs.

A trip is sealed in: the relay stays tripped (and publishes trip) for at least the seal-in
time, or until the grid condition shows its own breaker open, even if the current drops on
the very input that tripped it. A trip is therefore never coalesced away.

Transitions are data (`TRANSITIONS`, per state in priority order); after every input the
machine fires the first row of its state whose guard holds, until none does. The diagram in
docs/protection.md is drawn from the same rows (ied.protection.diagram).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from enum import Enum

from ied.protection.events import (
    Decision,
    Drop,
    GroupChange,
    Pickup,
    Rule,
    Trip,
    TripDelayed,
)
from ied.protection.groups import GridCondition, SettingGroup, SettingGroups
from ied.protection.roles import NeighbourRoles
from ied.protection.settings import ProtectionSettings


class State(Enum):
    IDLE = "not picked up"
    WINDOW = "picked up, waiting for neighbours"
    DELAYED = "rule 2 armed, waiting dt"
    TRIPPED = "trip issued, sealed in until the current drops"


class Guard(Enum):
    GROUP_PENDING = "new setting group"
    ABOVE_PICKUP = "forward current above pickup"
    BELOW_DROPOFF = "current below drop-off"
    DOWNSTREAM_CLEARED = "a downstream line cleared at both ends"
    TRIP_RELEASED = "current below drop-off, seal-in over or own breaker open"
    OPPOSITE_PICKED_UP = "opposite adjacent picked up"
    DOWNSTREAM_PAIR_PICKED_UP = "downstream pair picked up"
    WINDOW_EXPIRED = "neighbour window over"
    DELAY_EXPIRED = "dt over"


class Action(Enum):
    APPLY_GROUP = "GroupChange"
    PICKUP = "Pickup"
    DROP = "Drop"
    RESET = "Drop (downstream cleared)"
    ARM_DELAY = "TripDelayed"
    TRIP_RULE_1 = "Trip rule 1"
    TRIP_RULE_2 = "Trip rule 2"
    TRIP_RULE_3 = "Trip rule 3"


@dataclass(frozen=True, slots=True)
class Transition:
    state: State
    guard: Guard
    next_state: State
    action: Action


TRANSITIONS: tuple[Transition, ...] = (
    Transition(State.IDLE, Guard.GROUP_PENDING, State.IDLE, Action.APPLY_GROUP),
    Transition(State.IDLE, Guard.ABOVE_PICKUP, State.WINDOW, Action.PICKUP),
    Transition(State.WINDOW, Guard.BELOW_DROPOFF, State.IDLE, Action.DROP),
    Transition(State.WINDOW, Guard.OPPOSITE_PICKED_UP, State.TRIPPED, Action.TRIP_RULE_1),
    Transition(State.WINDOW, Guard.DOWNSTREAM_CLEARED, State.IDLE, Action.RESET),
    Transition(State.WINDOW, Guard.DOWNSTREAM_PAIR_PICKED_UP, State.DELAYED, Action.ARM_DELAY),
    Transition(State.WINDOW, Guard.WINDOW_EXPIRED, State.TRIPPED, Action.TRIP_RULE_3),
    Transition(State.DELAYED, Guard.BELOW_DROPOFF, State.IDLE, Action.DROP),
    Transition(State.DELAYED, Guard.OPPOSITE_PICKED_UP, State.TRIPPED, Action.TRIP_RULE_1),
    Transition(State.DELAYED, Guard.DOWNSTREAM_CLEARED, State.IDLE, Action.RESET),
    Transition(State.DELAYED, Guard.DELAY_EXPIRED, State.TRIPPED, Action.TRIP_RULE_2),
    Transition(State.TRIPPED, Guard.TRIP_RELEASED, State.IDLE, Action.DROP),
)

INITIAL_STATE = State.IDLE
SAME_INSTANT_S = 1e-9  # times closer than this are one instant (samples are >= 20 us apart)


class RelayMachine:
    """One relay's Fig. 7 logic. Every input returns the events it caused, in order."""

    def __init__(
        self,
        name: str,
        roles: NeighbourRoles,
        groups: SettingGroups,
        settings: ProtectionSettings,
        condition: GridCondition | None = None,
    ) -> None:
        self.name = name
        self.roles = roles
        self.groups = groups
        self.delay = settings.coordination.dt
        self.window = settings.neighbour_window
        self.dropoff_ratio = settings.dropoff_ratio
        self.seal_in = settings.trip_seal_in
        self._condition = condition if condition is not None else GridCondition()
        self._group = groups.select(self._condition)
        self._pending: SettingGroup | None = None
        self._state = INITIAL_STATE
        self._now = -math.inf
        self._current = 0.0
        self._picked: dict[str, bool] = dict.fromkeys(roles.names, False)
        self._window_end: float | None = None
        self._delay_end: float | None = None
        self._armed_pair: tuple[str, str] | None = None
        self._open_breakers: frozenset[str] = frozenset()
        self._newly_cleared = False  # set by a grid condition, for that input only
        self._seal_end: float | None = None
        guards: dict[Guard, Callable[[], bool]] = {
            Guard.GROUP_PENDING: lambda: self._pending is not None,
            Guard.ABOVE_PICKUP: lambda: self._current > self._group.pickup_a,
            Guard.BELOW_DROPOFF: lambda: self._current < self.dropoff_ratio * self._group.pickup_a,
            Guard.DOWNSTREAM_CLEARED: lambda: self._newly_cleared,
            Guard.TRIP_RELEASED: lambda: (
                self._current < self.dropoff_ratio * self._group.pickup_a
                and (_due(self._seal_end, self._now) or self.name in self._open_breakers)),
            Guard.OPPOSITE_PICKED_UP: lambda: self._picked[roles.opposite_adjacent],
            Guard.DOWNSTREAM_PAIR_PICKED_UP: lambda: self._picked_pair() is not None,
            Guard.WINDOW_EXPIRED: lambda: _due(self._window_end, self._now),
            Guard.DELAY_EXPIRED: lambda: _due(self._delay_end, self._now),
        }
        actions: dict[Action, Callable[[], Decision]] = {
            Action.APPLY_GROUP: self._apply_group,
            Action.PICKUP: self._pickup,
            Action.DROP: self._drop,
            Action.RESET: self._reset,
            Action.ARM_DELAY: self._arm_delay,
            Action.TRIP_RULE_1: lambda: self._trip(Rule.OPPOSITE_ADJACENT,
                                                   (roles.opposite_adjacent,)),
            Action.TRIP_RULE_2: lambda: self._trip(Rule.DOWNSTREAM, self._armed_pair or ()),
            Action.TRIP_RULE_3: lambda: self._trip(Rule.PROTECTION_FAILURE, ()),
        }
        # TRANSITIONS bound to this relay once, per state: a sample then costs a few calls,
        # not a lookup per guard (this runs for every sample of the merging unit).
        self._rows: dict[State, tuple[tuple[Callable[[], bool], Callable[[], Decision], State],
                                      ...]] = {
            s: tuple((guards[t.guard], actions[t.action], t.next_state)
                     for t in TRANSITIONS if t.state is s)
            for s in State
        }
        self._state_rows = self._rows[self._state]

    # -- state seen from outside -------------------------------------------------------

    @property
    def state(self) -> State:
        return self._state

    @property
    def active_group(self) -> SettingGroup:
        return self._group

    @property
    def condition(self) -> GridCondition:
        """The grid condition last heard: what selected the active or pending group."""
        return self._condition

    @property
    def pending_group(self) -> SettingGroup | None:
        """A group selected by the grid condition but held back while picked up."""
        return self._pending

    @property
    def picked_up(self) -> bool:
        """What the relay publishes as its own pickup status."""
        return self._state is not State.IDLE

    @property
    def neighbours_picked_up(self) -> tuple[str, ...]:
        """The neighbours this relay counts as picked up now (heard, healthy, pickup set)."""
        return tuple(sorted(name for name, picked in self._picked.items() if picked))

    @property
    def tripped(self) -> bool:
        return self._state is State.TRIPPED

    def next_deadline(self) -> float | None:
        """When `poll` next has something to do, or None."""
        if self._state is State.WINDOW:
            return self._window_end
        if self._state is State.DELAYED:
            return self._delay_end
        if self._state is State.TRIPPED and not _due(self._seal_end, self._now):
            return self._seal_end
        return None

    # -- inputs ------------------------------------------------------------------------

    def current(self, amps: float, now: float) -> list[Decision]:
        """A measured DC current sample, signed: positive flows into the protected line."""
        events = self._advance(now)
        self._current = amps
        return events + self._run()

    def neighbour(
        self, name: str, picked_up: bool, now: float, *, healthy: bool = True
    ) -> list[Decision]:
        """A neighbour's pickup status; `healthy=False` when its stream went stale."""
        if name not in self._picked:
            raise ValueError(f"{self.name}: {name!r} is not a configured neighbour")
        events = self._advance(now)
        self._picked[name] = picked_up and healthy
        return events + self._run()

    def grid_condition(self, condition: GridCondition, now: float,
                       open_breakers: frozenset[str] = frozenset()) -> list[Decision]:
        """The lines and sources out of service, from the grid-condition GOOSE, and the
        breakers (named by their relays) that are open."""
        events = self._advance(now)
        self._condition = condition
        selected = self.groups.select(condition)
        self._pending = None if selected == self._group else selected
        before, self._open_breakers = self._open_breakers, frozenset(open_breakers)
        self._newly_cleared = any(a in open_breakers and b in open_breakers
                                  and not (a in before and b in before)
                                  for a, b in self.roles.pairs)
        try:
            return events + self._run()
        finally:
            self._newly_cleared = False

    def poll(self, now: float) -> list[Decision]:
        """Let timers due by `now` fire."""
        return self._advance(now) + self._run()

    # -- engine ------------------------------------------------------------------------

    def _advance(self, now: float) -> list[Decision]:
        """Fire deadlines that passed before `now`, each at its own time; one on `now`'s
        instant is left for the input at `now` (fed first, then due)."""
        if now < self._now:
            raise ValueError(f"{self.name}: time went backwards: {now!r} < {self._now!r}")
        events: list[Decision] = []
        while (deadline := self.next_deadline()) is not None \
                and deadline < now - SAME_INSTANT_S:
            self._now = deadline
            events += self._run()
        self._now = now
        return events

    def _run(self) -> list[Decision]:
        # Terminates: the only self-loop clears its own guard, and a drop leaves the current
        # below pickup, so no row can fire twice on unchanged inputs.
        events: list[Decision] = []
        while True:
            for row in self._state_rows:
                if row[0]():  # the guard
                    break
            else:
                return events
            _, action, next_state = row
            events.append(action())
            self._state, self._state_rows = next_state, self._rows[next_state]

    def _picked_pair(self) -> tuple[str, str] | None:
        return next(
            (pair for pair in self.roles.pairs if self._picked[pair[0]] and self._picked[pair[1]]),
            None,
        )

    # -- actions -----------------------------------------------------------------------

    def _apply_group(self) -> Decision:
        assert self._pending is not None
        previous, self._group, self._pending = self._group, self._pending, None
        return GroupChange(self._now, previous.number, self._group.number, self._condition)

    def _pickup(self) -> Decision:
        self._window_end = self._now + self.window
        return Pickup(self._now, self._current, self._group.number)

    def _drop(self) -> Decision:
        self._window_end = self._delay_end = self._armed_pair = None
        return Drop(self._now, self._current)

    def _reset(self) -> Decision:
        self._newly_cleared = False
        return self._drop()

    def _arm_delay(self) -> Decision:
        self._armed_pair = self._picked_pair()
        self._delay_end = self._now + self.delay
        return TripDelayed(self._now, self._delay_end, self._armed_pair or ())

    def _trip(self, rule: Rule, neighbours: tuple[str, ...]) -> Decision:
        self._window_end = self._delay_end = None
        self._seal_end = self._now + self.seal_in
        return Trip(self._now, rule, self._current, self._group.number, neighbours)


def _due(deadline: float | None, now: float) -> bool:
    """A deadline that falls on an input's instant is due at that input, whatever the float
    rounding of the two sums (pickup + window at 3.107 s is not 3.127 to the last bit)."""
    return deadline is not None and now >= deadline - SAME_INSTANT_S
