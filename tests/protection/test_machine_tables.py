"""Tables IV and V as scenarios on the pure machine: R12 in every grid condition of Table III
(and in the fallback group), faults on L12 and its downstream lines, with the neighbours
picking up at skewed instants and their GOOSE arriving after the paper's transfer delay."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import pytest

from ied.protection.conventional import ConventionalSetting
from ied.protection.events import Decision, Drop, Rule, Trip, TripDelayed
from ied.protection.groups import GridCondition
from ied.protection.machine import RelayMachine
from ied.protection.settings import ProtectionSettings
from ied.protection.timer import first_operate_time
from tests.protection.protection_paper import PAPER, R12_ROLES, R12_TABLE, SETTINGS, r12_groups

GROUPS = r12_groups()
TIMES = PAPER["R12_operation_time_ms"]
COLUMNS: list[str] = TIMES["columns"]
TABLE_IV: dict[str, list] = TIMES["correct_adjacent_operation"]
TABLE_V: dict[str, list] = TIMES["adjacent_relay_failure"]
TRANSFER = PAPER["goose_transfer_delay_ms"]["without_security"] / 1000
WITH_SECURITY = PAPER["goose_transfer_delay_ms"]["with_security_up_to"] / 1000
SAMPLE = 1 / 4800
INCEPTION = 200.0
# Long enough for the window, a rule-2 delay and the drop-off after the breakers open.
END = INCEPTION + SETTINGS.neighbour_window + 2 * SETTINGS.coordination.dt + 0.01
LOAD = 80.0
# Neighbours pick up within +-0.1 ms of R12 (pickup skew).
SKEW = {"R21": 30e-6, "R23": -20e-6, "R32": 60e-6, "R24": 10e-6, "R42": 80e-6,
        "R25": -40e-6, "R52": 40e-6}
# Who of R12's neighbours sees each fault in its forward direction: the relays looking into
# the faulted line, and those at buses 3, 4, 5 looking towards bus 2, which feed it.
FORWARD = {
    "L12": {"R21", "R32", "R42", "R52"},
    "L23": {"R23", "R32", "R42", "R52"},
    "L24": {"R24", "R32", "R42", "R52"},
    "L25": {"R25", "R32", "R42", "R52"},
}
LINE_RELAYS = {"L12": ("R12", "R21"), "L23": ("R23", "R32"), "L24": ("R24", "R42"),
               "L25": ("R25", "R52")}

# R12 without communication: one pickup for all conditions, graded by dt over a downstream
# relay with the same pickup at the minimum time multiplier, at the highest current.
DOWNSTREAM_CONVENTIONAL = ConventionalSetting.from_table(R12_TABLE, margin=SETTINGS.pickup_margin)
CONVENTIONAL = DOWNSTREAM_CONVENTIONAL.graded(
    max(R12_TABLE.values()),
    DOWNSTREAM_CONVENTIONAL.operate_time(max(R12_TABLE.values())),
    SETTINGS.coordination.dt,
)


@dataclass(frozen=True)
class Fault:
    line: str
    condition: GridCondition
    current: float
    failed: str | None = None   # the neighbour that fails, if any
    failure: str = "none"       # "no pickup", "stale" or "silent"
    transfer: float = TRANSFER


def conditions(fault_line: str, column: str) -> list[tuple[GridCondition, float]]:
    """Table III cells of this source-outage column, minus the faulted line's own outage,
    plus the same source outage with all lines in (not in Table III: fallback group)."""
    sources = frozenset() if column == "none" else frozenset({column})
    cells = [(c, v) for c, v in R12_TABLE.items()
             if c.sources_out == sources and fault_line not in c.lines_out]
    cells.append((GridCondition(frozenset(), sources), min(v for _, v in cells)))
    return cells


def simulate(
    fault: Fault, settings: ProtectionSettings = SETTINGS
) -> tuple[list[Decision], list[tuple[float, float]]]:
    """Run R12 through the fault; returns its events and the current profile it saw."""
    relay = RelayMachine("R12", R12_ROLES, GROUPS, settings, fault.condition)
    updates: list[tuple[float, str, bool, bool]] = []   # (arrival, neighbour, picked, healthy)
    for name in sorted(R12_ROLES.names):
        if name == fault.failed and fault.failure == "silent":
            continue
        updates.append((INCEPTION - 1.0, name, False, True))          # healthy heartbeat
        if name == fault.failed:
            if fault.failure == "stale":
                updates.append((INCEPTION - 0.01, name, False, False))
        elif name in FORWARD[fault.line]:
            updates.append((INCEPTION + SKEW[name] + fault.transfer, name, True, True))
    cleared = END + 1.0
    same, opposite = LINE_RELAYS[fault.line]
    if fault.line != "L12" and fault.failed is None:
        # The downstream line's own relays trip by their rule 1 and open its breakers.
        trip = INCEPTION + max(SKEW[same], SKEW[opposite] + fault.transfer)
        cleared = trip + settings.coordination.clearing
        updates += [(cleared + fault.transfer, n, False, True) for n in FORWARD[fault.line]]

    profile = []
    k = -5
    while (now := INCEPTION + k * SAMPLE) < END:
        profile.append((now, fault.current if INCEPTION <= now < cleared else LOAD))
        k += 1
    inputs = sorted([(t, 0, u) for t, *u in updates] + [(t, 1, (i,)) for t, i in profile])
    events: list[Decision] = []
    for now, kind, data in inputs:
        # An event loop: timers due strictly earlier first, inputs of an instant before it.
        while (due := relay.next_deadline()) is not None and due < now:
            events += relay.poll(due)
        if kind == 0:
            name, picked, healthy = data
            events += relay.neighbour(name, picked, now, healthy=healthy)
        else:
            events += relay.current(data[0], now)
    return events + relay.poll(END), profile


def trips(events: list[Decision]) -> list[Trip]:
    return [e for e in events if isinstance(e, Trip)]


def conventional_time(profile: list[tuple[float, float]]) -> float | None:
    timer = CONVENTIONAL.timer(SETTINGS.coordination.relay_reset)
    return first_operate_time(timer, profile)


CELLS_IV = [(line, col) for line in TABLE_IV for col in COLUMNS]


@pytest.mark.parametrize(("line", "column"), CELLS_IV)
def test_table_iv_correct_adjacent_operation(line: str, column: str) -> None:
    paper = TABLE_IV[line][COLUMNS.index(column)]
    for condition, current in conditions(line, column):
        events, profile = simulate(Fault(line, condition, current))
        where = f"{line} fault, {condition}, {current} A"
        if paper is None:   # N/D: R12 leaves the downstream fault to R2x and R x2
            assert trips(events) == [], where
            assert [e.neighbours for e in events if isinstance(e, TripDelayed)] == [
                LINE_RELAYS[line]
            ], where
            assert isinstance(events[-1], Drop), where
            assert conventional_time(profile) is None, where   # graded: selective too
        else:               # own line: instant trip on R21's pickup
            assert trips(events) == [
                Trip(INCEPTION + SKEW["R21"] + TRANSFER, Rule.OPPOSITE_ADJACENT, current,
                     GROUPS.select(condition).number, ("R21",))
            ], where
            operate = trips(events)[0].time - INCEPTION
            assert operate < SETTINGS.neighbour_window, where
            conventional = conventional_time(profile)
            assert conventional is not None and conventional - INCEPTION > 100 * operate, where


FAILURES = ["no pickup", "stale", "silent"]
CELLS_V = [
    (line, col, failed, failure)
    for line in TABLE_V
    for col in COLUMNS
    for failed in ([LINE_RELAYS[line][1]] if line == "L12" else LINE_RELAYS[line])
    for failure in FAILURES
]


@pytest.mark.parametrize(("line", "column", "failed", "failure"), CELLS_V)
def test_table_v_adjacent_relay_failure(line: str, column: str, failed: str, failure: str) -> None:
    paper = TABLE_V[line][COLUMNS.index(column)]
    assert (paper is None) == (line == "L12")   # the paper studies L12 in Table IV only
    for condition, current in conditions(line, column):
        events, profile = simulate(Fault(line, condition, current, failed, failure))
        where = f"{line} fault, {failed} {failure}, {condition}"
        assert trips(events) == [
            Trip(INCEPTION + SETTINGS.neighbour_window, Rule.PROTECTION_FAILURE, current,
                 GROUPS.select(condition).number, ())
        ], where
        assert not any(isinstance(e, TripDelayed) for e in events), where
        conventional = conventional_time(profile)
        assert conventional is not None, where
        assert conventional - INCEPTION > SETTINGS.coordination.dt, where


@pytest.mark.parametrize(
    ("line", "transfer", "window", "rule"),
    [
        ("L12", SETTINGS.neighbour_window - SKEW["R21"] - 1e-6, SETTINGS.neighbour_window, 1),
        ("L12", SETTINGS.neighbour_window - SKEW["R21"] + 1e-6, SETTINGS.neighbour_window, 3),
        ("L23", SETTINGS.neighbour_window - SKEW["R32"] - 1e-6, SETTINGS.neighbour_window, 2),
        ("L23", SETTINGS.neighbour_window - SKEW["R32"] + 1e-6, SETTINGS.neighbour_window, 3),
        ("L12", WITH_SECURITY, 0.5e-3, 3),
        ("L23", WITH_SECURITY, 0.5e-3, 3),
        ("L12", WITH_SECURITY, 2e-3, 1),
        ("L23", WITH_SECURITY, 2e-3, 2),
    ],
)
def test_neighbour_window_must_cover_skew_and_transfer(
    line: str, transfer: float, window: float, rule: int
) -> None:
    """A GOOSE that arrives after the window turns an own-line or downstream fault into a
    'protection failure': with the paper's 1.8 ms secured transfer, 0.5 ms is too short."""
    settings = dataclasses.replace(SETTINGS, neighbour_window=window)
    condition, current = conditions(line, "none")[0]
    events, _ = simulate(Fault(line, condition, current, transfer=transfer), settings)
    if rule == 2:
        assert trips(events) == [] and any(isinstance(e, TripDelayed) for e in events)
    else:
        assert [t.rule for t in trips(events)] == [rule]
