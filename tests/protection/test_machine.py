import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ied.protection.events import Decision, Drop, GroupChange, Pickup, Rule, Trip, TripDelayed
from ied.protection.groups import GridCondition
from ied.protection.machine import RelayMachine, State
from tests.protection.protection_paper import R12_ROLES, SETTINGS, r12_groups

WINDOW = SETTINGS.neighbour_window
DT = SETTINGS.coordination.dt
GROUPS = r12_groups()
SENSITIVE = GROUPS.fallback            # all lines in service is not in Table III
L15_OUT = GridCondition.of(("L15",))   # group 1, the least sensitive
SEAL_IN = SETTINGS.trip_seal_in
FAULT = 600.0
T0 = 100.0                              # monotonic clocks do not start at zero


def machine(condition: GridCondition | None = None) -> RelayMachine:
    return RelayMachine("R12", R12_ROLES, GROUPS, SETTINGS, condition)


def picked_up(at: float = T0, current: float = FAULT) -> RelayMachine:
    m = machine()
    assert m.current(current, at) == [Pickup(at, current, SENSITIVE.number)]
    return m


def test_load_current_does_not_pick_up() -> None:
    m = machine()
    assert m.current(100.0, T0) == []
    assert not m.picked_up and m.next_deadline() is None


def test_reverse_fault_current_does_not_pick_up() -> None:
    m = machine()
    assert m.current(-5 * FAULT, T0) == []
    assert m.neighbour("R21", True, T0) == []
    assert m.state is State.IDLE


def test_pickup_opens_the_neighbour_window() -> None:
    m = picked_up()
    assert m.picked_up and m.state is State.WINDOW
    assert m.next_deadline() == T0 + WINDOW


def test_drop_off_has_hysteresis() -> None:
    m = picked_up()
    p = SENSITIVE.pickup_a
    assert m.current(0.96 * p, T0 + 1e-4) == []
    assert m.current(0.94 * p, T0 + 2e-4) == [Drop(T0 + 2e-4, 0.94 * p)]
    assert m.state is State.IDLE and m.next_deadline() is None
    assert m.poll(T0 + 1.0) == []


def test_rule_1_trips_when_the_opposite_relay_picks_up() -> None:
    m = picked_up()
    at = T0 + 0.2e-3
    assert m.neighbour("R21", True, at) == [
        Trip(at, Rule.OPPOSITE_ADJACENT, FAULT, SENSITIVE.number, ("R21",))
    ]
    assert m.tripped and m.next_deadline() == at + SEAL_IN


def test_rule_1_already_known_at_pickup_trips_at_once() -> None:
    m = machine()
    m.neighbour("R21", True, T0 - 1e-4)
    events = m.current(FAULT, T0)
    assert [type(e) for e in events] == [Pickup, Trip]
    assert events[1] == Trip(T0, Rule.OPPOSITE_ADJACENT, FAULT, SENSITIVE.number, ("R21",))


def test_rule_2_trips_after_dt_if_the_current_persists() -> None:
    m = picked_up()
    m.neighbour("R42", True, T0 + 1e-4)
    armed_at = T0 + 2e-4
    assert m.neighbour("R24", True, armed_at) == [
        TripDelayed(armed_at, armed_at + DT, ("R24", "R42"))
    ]
    assert m.state is State.DELAYED and m.next_deadline() == armed_at + DT
    assert m.poll(armed_at + DT - 1e-6) == []
    assert m.poll(armed_at + DT) == [
        Trip(armed_at + DT, Rule.DOWNSTREAM, FAULT, SENSITIVE.number, ("R24", "R42"))
    ]


def test_rule_2_does_not_trip_when_the_downstream_relay_clears() -> None:
    m = picked_up()
    m.neighbour("R23", True, T0 + 1e-4)
    m.neighbour("R32", True, T0 + 1e-4)
    cleared = T0 + SETTINGS.coordination.clearing + 1e-3
    assert m.current(50.0, cleared) == [Drop(cleared, 50.0)]
    assert m.poll(T0 + 1.0) == []


def test_rule_1_after_rule_2_upgrades_to_instant_trip() -> None:
    m = picked_up()
    m.neighbour("R25", True, T0 + 1e-4)
    m.neighbour("R52", True, T0 + 1e-4)
    at = T0 + 5e-3
    assert m.neighbour("R21", True, at) == [
        Trip(at, Rule.OPPOSITE_ADJACENT, FAULT, SENSITIVE.number, ("R21",))
    ]


@pytest.mark.parametrize(
    "neighbours",
    [(), ("R23",), ("R32",), ("R23", "R42"), ("R32", "R42", "R52"), ("R24", "R52")],
    ids=lambda n: "+".join(n) or "none",
)
def test_rule_3_when_no_rule_applies_within_the_window(neighbours: tuple[str, ...]) -> None:
    m = picked_up()
    for name in neighbours:
        assert m.neighbour(name, True, T0 + 1e-4) == []
    assert m.poll(T0 + WINDOW) == [
        Trip(T0 + WINDOW, Rule.PROTECTION_FAILURE, FAULT, SENSITIVE.number, ())
    ]


@pytest.mark.parametrize("second", [0, 1, 2, 3, 7, 60])
def test_the_window_ends_at_the_sample_on_its_instant_wherever_the_clock_is(
        second: int) -> None:
    """Sample n of a 1000/s clock is n / 1000: the window of a pickup at sample n ends at
    sample n + 20 however the two float sums round, at 0.1 s or at a minute."""
    rate, start = 1000, second * 1000 + 107
    m = machine()
    m.current(FAULT, start / rate)
    ends = start + round(WINDOW * rate)
    for n in range(start + 1, ends):
        assert m.current(FAULT, n / rate) == []
    assert [type(e) for e in m.current(FAULT, ends / rate)] == [Trip]


@pytest.mark.parametrize("ulps", [-2, -1, 0, 1, 2])
def test_a_current_gone_on_the_windows_last_instant_drops_wherever_it_rounds(
        ulps: int) -> None:
    """The input on the window's end instant is fed before the window is judged, however
    the end's float sits against the input's time."""
    m = picked_up(3.107)
    end = 3.107 + WINDOW
    for _ in range(abs(ulps)):
        end = math.nextafter(end, math.inf if ulps > 0 else -math.inf)
    assert [type(e) for e in m.current(0.0, end)] == [Drop]


def test_late_processing_reports_rule_3_at_its_due_time() -> None:
    m = picked_up()
    events = m.neighbour("R21", True, T0 + 10 * WINDOW)
    assert events == [Trip(T0 + WINDOW, Rule.PROTECTION_FAILURE, FAULT, SENSITIVE.number, ())]


def test_stale_neighbour_counts_as_failed() -> None:
    m = machine()
    m.neighbour("R21", True, T0 - 1e-3)
    m.neighbour("R21", True, T0 - 1e-4, healthy=False)
    assert m.current(FAULT, T0) == [Pickup(T0, FAULT, SENSITIVE.number)]
    assert [e.rule for e in m.poll(T0 + WINDOW) if isinstance(e, Trip)] == [3]


def test_stream_healthy_again_counts_again() -> None:
    m = picked_up()
    m.neighbour("R21", False, T0 + 1e-4, healthy=False)
    events = m.neighbour("R21", True, T0 + 2e-4)
    assert [e.rule for e in events if isinstance(e, Trip)] == [1]


OFFSETS = {"just inside": -1e-6, "at the end": 0.0, "just outside": 1e-6}


@pytest.mark.parametrize("where", OFFSETS)
def test_opposite_pickup_near_the_window_end(where: str) -> None:
    m = picked_up()
    events = m.neighbour("R21", True, T0 + WINDOW + OFFSETS[where])
    trips = [e for e in events if isinstance(e, Trip)]
    assert len(trips) == 1
    if where == "just outside":
        assert trips[0] == Trip(T0 + WINDOW, Rule.PROTECTION_FAILURE, FAULT, 7, ())
    else:
        assert trips[0].rule == Rule.OPPOSITE_ADJACENT


@pytest.mark.parametrize("where", OFFSETS)
def test_downstream_pair_completing_near_the_window_end(where: str) -> None:
    m = picked_up()
    m.neighbour("R32", True, T0 + 1e-4)
    at = T0 + WINDOW + OFFSETS[where]
    events = m.neighbour("R23", True, at)
    if where == "just outside":
        assert events == [Trip(T0 + WINDOW, Rule.PROTECTION_FAILURE, FAULT, 7, ())]
    else:
        assert events == [TripDelayed(at, at + DT, ("R23", "R32"))]


def test_polling_an_instant_before_feeding_it_closes_the_window() -> None:
    m = picked_up()
    assert [e.rule for e in m.poll(T0 + WINDOW) if isinstance(e, Trip)] == [3]
    assert m.neighbour("R21", True, T0 + WINDOW) == []


def test_after_a_trip_the_relay_resets_when_the_current_goes_and_the_seal_in_is_over() -> None:
    m = picked_up()
    m.neighbour("R21", True, T0 + 1e-4)
    assert m.current(FAULT, T0 + 1e-3) == []
    assert m.current(0.0, T0 + 0.03) == []          # sealed in: still tripped
    assert m.tripped and m.next_deadline() == T0 + 1e-4 + SEAL_IN
    assert m.poll(T0 + 1.0) == [Drop(T0 + 1e-4 + SEAL_IN, 0.0)]
    m.neighbour("R21", False, T0 + 1.0)
    assert m.current(FAULT, T0 + 2.0) == [Pickup(T0 + 2.0, FAULT, 7)]


def test_a_trip_whose_current_drops_on_the_same_input_stays_tripped() -> None:
    """The rule-2 delay ends on the sample on which the current falls below drop-off: the
    deadline fires first (at its own time), and the trip must not vanish in the same input."""
    m = picked_up()
    m.neighbour("R23", True, T0 + 1e-4)
    m.neighbour("R32", True, T0 + 1e-4)
    assert m.state is State.DELAYED
    events = m.current(0.0, T0 + 1e-4 + DT + 1e-3)
    assert [type(e) for e in events] == [Trip]
    assert m.tripped and m.picked_up


def test_the_seal_in_ends_when_the_own_breaker_is_seen_open() -> None:
    m = picked_up()
    m.neighbour("R21", True, T0 + 1e-4)
    m.current(0.0, T0 + 0.01)
    assert m.tripped
    events = m.grid_condition(GridCondition.of(("L12",)), T0 + 0.025,
                              frozenset({"R12", "R21"}))
    assert [type(e) for e in events] == [Drop]
    assert m.state is State.IDLE


def test_a_downstream_line_cleared_at_both_ends_resets_an_armed_rule_2() -> None:
    """The current after the clearing is load: the relay takes the new condition's group
    instead of tripping on it when dt ends."""
    m = picked_up()
    m.neighbour("R23", True, T0 + 1e-4)
    m.neighbour("R32", True, T0 + 1e-4)
    assert m.state is State.DELAYED
    after = 1.02 * SENSITIVE.pickup_a
    m.current(after, T0 + 0.02)
    events = m.grid_condition(GridCondition.of(("L23",)), T0 + 0.021,
                              frozenset({"R23", "R32"}))
    assert [type(e) for e in events] == [Drop, GroupChange]
    assert m.active_group == GROUPS.select(GridCondition.of(("L23",)))
    assert m.poll(T0 + 1.0) == []
    assert not m.tripped


def test_a_downstream_line_open_at_one_end_only_keeps_the_backup_running() -> None:
    m = picked_up()
    m.neighbour("R23", True, T0 + 1e-4)
    m.neighbour("R32", True, T0 + 1e-4)
    assert m.grid_condition(GridCondition.of(("L23",)), T0 + 0.021, frozenset({"R32"})) == []
    assert [type(e) for e in m.poll(T0 + 1.0)] == [Trip]


def test_group_change_while_idle_applies_at_once() -> None:
    m = machine()
    assert m.active_group.number == 7
    assert m.grid_condition(L15_OUT, T0) == [GroupChange(T0, 7, 1, L15_OUT)]
    assert m.active_group.number == 1
    between = (SENSITIVE.pickup_a + GROUPS.group(1).pickup_a) / 2
    assert m.current(between, T0 + 1e-3) == []
    assert m.grid_condition(GridCondition(), T0 + 2e-3) == [
        GroupChange(T0 + 2e-3, 1, 7, GridCondition()),
        Pickup(T0 + 2e-3, between, 7),
    ]


def test_group_change_during_a_fault_waits_for_the_drop() -> None:
    m = machine(L15_OUT)
    fault = 0.9 * GROUPS.group(1).lower_a
    m.current(fault, T0)
    m.neighbour("R23", True, T0 + 1e-4)
    m.neighbour("R32", True, T0 + 1e-4)
    later = GridCondition.of(("L15", "L23"))   # not in Table III -> most sensitive group
    assert m.grid_condition(later, T0 + 1e-3) == []
    assert m.active_group.number == 1 and m.pending_group == SENSITIVE
    # 0.94 x group 1's pickup drops out in group 1 though it is far above group 7's pickup;
    # then group 7 applies, and with R23 and R32 still picked up rule 2 arms again.
    low, at = 0.94 * GROUPS.group(1).pickup_a, T0 + 0.025
    assert m.current(low, at) == [
        Drop(at, low),
        GroupChange(at, 1, 7, later),
        Pickup(at, low, 7),
        TripDelayed(at, at + DT, ("R23", "R32")),
    ]


def test_group_change_reverted_during_a_fault_is_forgotten() -> None:
    m = machine(L15_OUT)
    m.current(FAULT, T0)
    m.grid_condition(GridCondition(), T0 + 1e-4)
    m.grid_condition(L15_OUT, T0 + 2e-4)
    assert m.pending_group is None
    events = m.neighbour("R21", True, T0 + 3e-4) + m.current(0.0, T0 + 0.03)
    assert not any(isinstance(e, GroupChange) for e in events)


def test_unknown_neighbour_is_a_wiring_error() -> None:
    with pytest.raises(ValueError, match="'R99' is not a configured neighbour"):
        machine().neighbour("R99", True, T0)


def test_time_must_not_go_backwards() -> None:
    m = picked_up()
    with pytest.raises(ValueError, match="backwards"):
        m.poll(T0 - 1.0)


NAMES = sorted(R12_ROLES.names)
inputs = st.lists(
    st.one_of(
        st.tuples(st.just("current"), st.floats(-1000.0, 1000.0)),
        st.tuples(st.just("neighbour"), st.sampled_from(NAMES), st.booleans(), st.booleans()),
        st.tuples(st.just("condition"), st.sampled_from([GridCondition(), L15_OUT])),
        st.tuples(st.just("poll"),),
    ).flatmap(lambda i: st.tuples(st.floats(0.0, 0.02), st.just(i))),
    max_size=60,
)


@settings(max_examples=300)
@given(inputs)
def test_invariants_under_any_input_sequence(steps: list) -> None:
    m, now = machine(), T0
    events: list[Decision] = []
    for gap, item in steps:
        now += gap
        kind = item[0]
        if kind == "current":
            events += m.current(item[1], now)
        elif kind == "neighbour":
            events += m.neighbour(item[1], item[2], now, healthy=item[3])
        elif kind == "condition":
            events += m.grid_condition(item[1], now)
        else:
            events += m.poll(now)
        assert m.picked_up == (m.state is not State.IDLE)
    times = [e.time for e in events]
    assert times == sorted(times)
    picked_at = armed = None
    for e in events:
        if isinstance(e, Pickup):
            assert picked_at is None
            picked_at, armed, tripped = e.time, None, False
        elif isinstance(e, Drop):
            assert picked_at is not None
            picked_at = None
        elif isinstance(e, TripDelayed):
            assert picked_at is not None and e.deadline == pytest.approx(e.time + DT)
            armed = e
        elif isinstance(e, Trip):
            assert picked_at is not None and not tripped
            tripped = True
            if e.rule == Rule.PROTECTION_FAILURE:
                assert e.time == pytest.approx(picked_at + WINDOW) and armed is None
            elif e.rule == Rule.DOWNSTREAM:
                assert armed is not None and e.time == armed.deadline
            else:
                assert e.time <= picked_at + (DT if armed else WINDOW) + 1e-12
        elif isinstance(e, GroupChange):
            assert picked_at is None
