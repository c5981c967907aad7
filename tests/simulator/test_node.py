"""The grid-state publisher without I/O, from the SCD and the shipped grid: its condition
GOOSE, one SV frame per merging unit per sample on the model's clock, fault inception, and a
relay's breaker opening `clearing` model seconds after its trip GOOSE arrives."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from ied.goose.pdu import decode_frame
from ied.goose.publisher import GoosePublisher
from ied.grid.model import GridModelError
from ied.grid.programme import Programme
from ied.grid.scenario import Scenario, load_scenario
from ied.grid.topology import load_grid
from ied.runtime.log_events import (
    BREAKER_OPEN,
    BreakerOpen,
    CellEnded,
    CellStarted,
    FaultInception,
    TripReceived,
)
from ied.scl.loader import load
from ied.scl.model import SclDocument
from ied.scl.naming import DataSetNames
from ied.security.extension import verify
from ied.security.mac import HMAC_SHA256_128
from ied.security.provision import provision_keystore
from ied.simulator.node import FIRST_SAMPLE, GridNode
from ied.simulator.wiring import grid_wiring
from ied.sv.pdu import decode_frame as sv_decode
from tests.relay.peers import PROTECTION, REPO, SCD, status, wiring_of

L12 = REPO / "configs" / "scenarios" / "l12-pole-pole.yaml"
CLEARING = PROTECTION.coordination.clearing


@pytest.fixture(scope="module")
def scd() -> SclDocument:
    return load(SCD)


def grid_node(scd: SclDocument, scenario: Path | None = None, **options: Any) -> GridNode:
    grid = load_grid(REPO / "configs" / "microgrid.yaml")
    case = load_scenario(scenario, grid) if scenario else Scenario("steady", float("inf"))
    wiring = grid_wiring(scd, "GRID")
    return GridNode(wiring, case.build_model(grid), bytes.fromhex("020000000001"),
                    sample_rate=wiring.merging_units[0].stream.smp_rate, clearing=CLEARING,
                    start=10.0, **options)


def trip(scd: SclDocument, relay: str, tripped: bool = True) -> bytes:
    publisher = GoosePublisher(wiring_of(scd, relay).status, bytes(6))
    return publisher.change(status(True, tripped), 10.0, 1.7e9)


def sample_until(node: GridNode, model_time_s: float) -> list[object]:
    events: list[object] = []
    while node.model.time_s < model_time_s - 1e-9:
        events += node.sample(node.next_sample(), 1.7e9).events
    return events


def test_start_publishes_every_breaker_closed_and_every_source_in_service(
        scd: SclDocument) -> None:
    node = grid_node(scd)
    frames = node.start(10.0, 1.7e9).frames
    assert len(frames) == 1
    frame = decode_frame(frames[0])
    assert frame.pdu.gocb_ref == node.wiring.condition.gocb_ref
    values = [d.value for d in frame.pdu.all_data]
    assert len(values) == len(node.wiring.breakers) + len(node.wiring.sources)
    assert all(values)


def test_each_sample_sends_one_frame_per_merging_unit_on_the_model_clock(
        scd: SclDocument) -> None:
    units = frozenset({"MU1", "MU2"})
    node = grid_node(scd, merging_units=units)
    node.start(10.0, 1.7e9)
    assert node.next_sample() == 10.0
    first = [sv_decode(f) for f in node.sample(10.0, 1.7e9).frames]
    second = [sv_decode(f) for f in node.sample(node.next_sample(), 1.7e9).frames]
    ids = {mu.stream.sv_id for mu in node.wiring.merging_units if mu.name in units}
    assert {f.asdus[0].sv_id for f in first} == ids
    assert {a.smp_cnt for f in first for a in f.asdus} == {FIRST_SAMPLE}
    assert {a.smp_cnt for f in second for a in f.asdus} == {FIRST_SAMPLE + 1}
    assert node.samples_sent == 2
    assert node.next_sample() == pytest.approx(10.0 + 2 / node.rate)
    assert node.model.time_s == pytest.approx(2 / node.rate)


def test_fault_inception_is_one_typed_event_at_its_sample(scd: SclDocument) -> None:
    node = grid_node(scd, L12)
    events = sample_until(node, 0.2)
    inceptions = [e for e in events if isinstance(e, FaultInception)]
    assert len(inceptions) == 1
    assert "L12" in inceptions[0].fault
    assert inceptions[0].model_time_s == pytest.approx(0.1, abs=1 / node.rate)


def test_a_trip_opens_its_breaker_after_the_clearing_time_and_publishes_it(
        scd: SclDocument) -> None:
    node = grid_node(scd)
    node.start(10.0, 1.7e9)
    sample_until(node, 0.05)
    received = node.receive(trip(scd, "R12"), 10.05, 1.7e9)
    assert received.events == [TripReceived(node.model.time_s, "R12",
                                            node.model.time_s + CLEARING)]
    assert node.receive(trip(scd, "R12"), 10.05, 1.7e9).events == []  # already due to open
    opened_at = node.model.time_s + CLEARING
    before = sample_until(node, opened_at - 1 / node.rate)
    assert not [e for e in before if isinstance(e, BreakerOpen)]
    assert node.model.breaker_closed("R12")
    out = node.sample(node.next_sample(), 1.7e9)
    assert out.events == [BreakerOpen(node.model.time_s, "R12")]
    assert not node.model.breaker_closed("R12")
    condition = decode_frame(out.frames[-1])
    closed = dict(zip(node.wiring.breakers, (d.value for d in condition.pdu.all_data),
                      strict=False))
    assert closed["R12"] is False and closed["R21"] is True
    assert [(r.event, r.fields()) for r in out.records()] == [
        (BREAKER_OPEN, {"model_time_s": node.model.time_s, "relay": "R12"})]


@pytest.mark.parametrize("heard", [("R12", "R21"), ("R21", "R12")])
def test_breakers_due_at_one_sample_open_in_one_order_whatever_order_their_trips_came(
        scd: SclDocument, heard: tuple[str, str]) -> None:
    node = grid_node(scd)
    node.start(10.0, 1.7e9)
    sample_until(node, 0.05)
    for relay in heard:  # one sample, the order the host happened to run the two relays
        node.receive(trip(scd, relay), 10.05, 1.7e9)
    events = sample_until(node, 0.05 + CLEARING + 1 / node.rate)
    assert [e.relay for e in events if isinstance(e, BreakerOpen)] == ["R12", "R21"]


def programme_node(scd: SclDocument) -> GridNode:
    """The L12 fault, then a cell with S1 out, back to back."""
    grid = load_grid(REPO / "configs" / "microgrid.yaml")
    l12 = load_scenario(L12, grid)
    programme = Programme.back_to_back([l12, Scenario("S1 out, no fault", 0.2,
                                                      source_outages=("S1",))])
    wiring = grid_wiring(scd, "GRID")
    return GridNode(wiring, l12.build_model(grid), bytes.fromhex("020000000001"),
                    sample_rate=wiring.merging_units[0].stream.smp_rate, clearing=CLEARING,
                    start=10.0, programme=programme)


def test_a_sample_made_ahead_is_the_one_made_at_its_send_with_trips_heard_between(
        scd: SclDocument) -> None:
    """The paced grid steps the model while it waits for the relays: a trip heard after
    that step counts from the last sample sent, a programme's next cell still begins after
    the statuses sent before it, and every frame and event is as if the step had waited."""
    runs: list[list[tuple[list[bytes], list[object]]]] = []
    for ahead in (True, False):
        node = programme_node(scd)
        assert node.programme is not None
        boundary = round(node.programme.starts[1] * node.rate)
        # before the last cell's last sample, before the next cell's first, after it
        trips = {120: "R12", boundary: "R21", boundary + 1: "R25", boundary + 2: "R23"}
        run = [(node.start(10.0, 1.7e9).frames, [])]
        for n in range(1, boundary + 100):
            if ahead:
                node.prepare(1.7e9)
                assert node.time_s == pytest.approx((n - 1) / node.rate)
            if n in trips:
                run.append(([], list(node.receive(trip(scd, trips[n]), 10.0, 1.7e9).events)))
            out = node.sample(node.next_sample(), 1.7e9)
            run.append((out.frames, out.events))
        runs.append(run)
    assert runs[0] == runs[1]
    opened = [e for _, events in runs[0] for e in events if isinstance(e, BreakerOpen)]
    assert [e.relay for e in opened] == ["R12", "R23"]  # R21's and R25's: the last cell's
    assert opened[0].model_time_s == pytest.approx(0.119 + CLEARING)


class Origins:
    """R12's trips all made on one sample, behind a simulator leading by `lead`."""

    def __init__(self, smp_cnt: int, lead: int) -> None:
        self.smp_cnt, self.lead = smp_cnt, lead

    def locate(self, relay: str, st_num: int) -> tuple[int, int] | None:
        return (self.smp_cnt, self.lead) if relay == "R12" else None


@pytest.mark.parametrize("heard_after", [0, 1, 3])
def test_behind_a_lead_a_trip_counts_from_its_sample_however_late_it_came(
        scd: SclDocument, heard_after: int) -> None:
    """Made on the sample at 50 ms with a lead of 4: heard 0, 1 or 3 samples later, its
    breaker opens at the same instant, as if heard 3 samples after its sample."""
    node = grid_node(scd, origins=Origins(smp_cnt=50, lead=4))  # 1000/s: smpCnt 50
    node.start(10.0, 1.7e9)
    sample_until(node, 0.05 + heard_after / node.rate)
    received = node.receive(trip(scd, "R12"), 10.05, 1.7e9)
    assert [e.opens_at_s for e in received.events
            if isinstance(e, TripReceived)] == [pytest.approx(0.05 + 3 / node.rate + CLEARING)]


def test_status_without_trip_and_a_silent_relays_trip_change_nothing(
        scd: SclDocument) -> None:
    node = grid_node(scd, silent=frozenset({"R21"}))
    node.start(10.0, 1.7e9)
    node.sample(10.0, 1.7e9)
    assert node.receive(trip(scd, "R12", tripped=False), 10.0, 1.7e9).events == []
    assert node.receive(trip(scd, "R21"), 10.0, 1.7e9).events == []
    sample_until(node, 0.1)
    assert node.model.breaker_closed("R12") and node.model.breaker_closed("R21")


def test_rebase_puts_the_next_sample_now_and_says_how_much_was_given_up(
        scd: SclDocument) -> None:
    node = grid_node(scd)
    node.sample(10.0, 1.7e9)
    due = node.next_sample()
    assert node.rebase(due - 0.5) == 0.0 and node.next_sample() == due  # early: nothing
    assert node.rebase(due + 0.25) == pytest.approx(0.25)
    assert node.next_sample() == pytest.approx(due + 0.25)
    assert node.next_deadline() <= node.next_sample()


def test_with_keys_it_signs_what_it_sends_and_opens_no_breaker_on_an_unsigned_trip(
        scd: SclDocument) -> None:
    """Given a key file for the SCD's control blocks: every merging unit's frame and the
    grid condition carry a valid tag, and a trip GOOSE without one (a forger's) is
    rejected and schedules nothing, while the signed one does."""
    names = DataSetNames.from_document(scd)
    keys = provision_keystore([*names.goose, *names.sv], HMAC_SHA256_128, seed="test")
    node = grid_node(scd, keys=keys)
    condition = node.start(10.0, 1.7e9).frames[0]
    assert verify(condition, keys.ring(node.wiring.condition.gocb_ref), 10.0) is None
    frames = node.sample(node.next_sample(), 1.7e9).frames
    assert len(frames) == len(node.wiring.merging_units)
    for frame in frames:
        sv_id = sv_decode(frame).asdus[0].sv_id
        assert verify(frame, keys.ring(sv_id), 0.0) is None
    assert node.receive(trip(scd, "R12"), 10.01, 1.7e9).events == []
    assert node.trips_in.counts == {"rejected:auth-missing": 1}
    r12 = wiring_of(scd, "R12").status
    signed = GoosePublisher(r12, bytes(6), keys=keys.ring(r12.gocb_ref))
    received = node.receive(signed.change(status(True, True), 10.0, 1.7e9), 10.01, 1.7e9)
    assert [type(e) for e in received.events] == [TripReceived]


def test_channels_saturate_at_int32_and_a_model_gone_non_finite_is_a_clear_error(
        scd: SclDocument, monkeypatch: pytest.MonkeyPatch) -> None:
    node = grid_node(scd)
    real = node.model.advance

    def huge(steps: int) -> Any:
        measured = real(steps)
        return measured._replace(relay_currents=measured.relay_currents * 0 + 3e6)  # 3 MA

    monkeypatch.setattr(node.model, "advance", huge)
    frames = node.sample(node.next_sample(), 1.7e9).frames
    assert {value for f in frames for asdu in sv_decode(f).asdus
            for value, _ in asdu.samples} == {2**31 - 1}  # INT32 saturates, never wraps

    def diverged(steps: int) -> Any:
        measured = real(steps)
        return measured._replace(relay_currents=measured.relay_currents * float("nan"))

    monkeypatch.setattr(node.model, "advance", diverged)
    with pytest.raises(GridModelError, match="not finite"):
        node.sample(node.next_sample(), 1.7e9)


def test_a_programme_runs_its_cells_on_one_clock_each_from_its_own_steady_state(
        scd: SclDocument) -> None:
    node = programme_node(scd)
    programme = node.programme
    assert programme is not None
    assert [type(e) for e in node.start(10.0, 1.7e9).events] == [CellStarted]
    sample_until(node, 0.12)
    node.receive(trip(scd, "R12"), 10.12, 1.7e9)
    events = sample_until(node, programme.starts[1])
    ended = [e for e in events if isinstance(e, CellEnded)]
    assert [(e.cell, e.breakers_open) for e in ended] == [(0, ("R12",))]
    assert ended[0].model_time_s == pytest.approx(programme.end_s(0))
    assert node.model.fault is None                      # the rest is without the fault
    out = node.sample(node.next_sample(), 1.7e9)
    started = [e for e in out.events if isinstance(e, CellStarted)]
    assert [(e.cell, e.source_outages, e.fault) for e in started] == [(1, ("S1",), None)]
    assert started[0].model_time_s == pytest.approx(programme.starts[1])
    assert node.model.time_s == pytest.approx(programme.starts[1] + 1 / node.rate)
    assert node.model.breaker_closed("R12")              # the next cell's steady state
    condition = decode_frame(out.frames[0])              # published before its samples
    assert condition.pdu.gocb_ref == node.wiring.condition.gocb_ref
    values = dict(zip([*node.wiring.breakers, *node.wiring.sources],
                      (d.value for d in condition.pdu.all_data), strict=True))
    assert values["R12"] is True and values["S1"] is False


def test_it_keeps_the_highest_status_stnum_heard_from_each_relay(scd: SclDocument) -> None:
    node = grid_node(scd)
    publisher = GoosePublisher(wiring_of(scd, "R12").status, bytes(6))
    first = publisher.change(status(True), 10.0, 1.7e9)
    second = publisher.change(status(False), 10.001, 1.7e9)
    node.receive(second, 10.002, 1.7e9)
    node.receive(first, 10.003, 1.7e9)   # an old one changes nothing
    assert node.status_heard["R12"] == 2
    assert set(node.status_heard) == {t.relay for t in node.wiring.trips}  # all it hears


@pytest.mark.parametrize("states", [1, 3])
def test_a_relay_started_again_counts_its_states_from_one_and_its_trip_is_heard(
        scd: SclDocument, states: int) -> None:
    """Its new life's stNum starts again at 1, below or at what the grid heard from the last
    (a relay that never changed state restarts at the same stNum, its sqNum back to 0): the
    grid waits for those statuses as news (pacing) and takes its trip in the cell it is in."""
    node = programme_node(scd)
    programme = node.programme
    assert programme is not None
    node.start(10.0, 1.7e9)
    first_life = GoosePublisher(wiring_of(scd, "R12").status, bytes(6))
    for n in range(states):
        node.receive(first_life.change(status(n % 2 == 0), 10.0 + n / 1000, 1.7e9 + n), 10.0,
                     1.7e9)
    node.receive(first_life.poll(10.5, 1.7e9 + 5)[0], 10.5, 1.7e9)  # a retransmission
    assert node.status_heard["R12"] == states
    sample_until(node, programme.starts[1] + 0.01)        # cell 1: R12's 3 states were before
    second_life = GoosePublisher(wiring_of(scd, "R12").status, bytes(6))
    node.receive(second_life.change(status(True), 11.0, 1.7e9 + 10), 11.0, 1.7e9)
    assert node.status_heard["R12"] == 1
    received = node.receive(second_life.change(status(True, True), 11.001, 1.7e9 + 11),
                            11.001, 1.7e9)
    assert received.events == [TripReceived(node.model.time_s, "R12",
                                            node.model.time_s + CLEARING)]
    assert node.status_heard["R12"] == 2
