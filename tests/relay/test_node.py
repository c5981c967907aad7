"""R12 as a whole IED without I/O: real frames in (its neighbours' GOOSE, its merging unit's
SV), decisions and its own status GOOSE out. Protection time is the SV sample clock: one
sample is one period of the SCD's smpRate, whatever the wall clock does."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import pytest

from ied.goose.pdu import decode_frame
from ied.protection.events import Pickup, Trip, TripDelayed
from ied.relay.node import HEALTH_ALARM, HEALTH_OK, RelayNode
from ied.scl.loader import load
from ied.sv.pdu import decode_frame as sv_decode
from ied.sv.pdu import encode_frame as sv_encode
from tests.relay.peers import PROTECTION, SCD, Peers, r12_groups, wiring_of

SAMPLE = 1 / wiring_of(load(SCD), "R12").measurement.stream.smp_rate  # the SCD's rate


@pytest.fixture
def r12(scd: Any) -> tuple[RelayNode, Peers]:
    wiring = wiring_of(scd, "R12")
    return RelayNode(wiring, r12_groups(), PROTECTION, bytes.fromhex("020000000012")), \
        Peers(scd, wiring)


def feed(node: RelayNode, frames: list[bytes], now: float) -> tuple[list[Any], list[bytes]]:
    decisions, sent = [], []
    for frame in frames:
        out = node.receive(frame, now, 1.7e9 + now)
        decisions += out.decisions
        sent += out.frames
    out = node.poll(now, 1.7e9 + now)
    return decisions + out.decisions, sent + out.frames


def samples(node: RelayNode, peers: Peers, amps: float, seconds: float, now: float
            ) -> tuple[list[Any], list[bytes]]:
    """Feed `seconds` worth of samples of one current."""
    return feed(node, [peers.current(amps) for _ in range(round(seconds / SAMPLE))], now)


def published(frames: list[bytes]) -> list[tuple[bool, bool]]:
    """(pickup, trip) of every status frame the node sent."""
    return [(f.pdu.all_data[0].value, f.pdu.all_data[2].value)
            for f in map(decode_frame, frames)]


def test_status_goose_comes_from_scl_and_reports_health(r12: tuple[RelayNode, Peers]) -> None:
    node, peers = r12
    frame = decode_frame(node.start(0.0, 1.7e9).frames[0])
    assert frame.pdu.gocb_ref == node.wiring.status.gocb_ref
    assert frame.header.appid == node.wiring.status.appid
    assert frame.header.vlan_id == node.wiring.status.vlan_id
    assert frame.pdu.all_data[4].value == HEALTH_ALARM  # no current measured yet
    _, sent = feed(node, [peers.current(10.0)], SAMPLE)
    assert decode_frame(sent[-1]).pdu.all_data[4].value == HEALTH_OK


def test_own_line_fault_trips_by_rule_1_over_goose(r12: tuple[RelayNode, Peers]) -> None:
    node, peers = r12
    node.start(0.0, 1.7e9)
    pickup = node.machine.active_group.pickup_a
    decisions, sent = feed(node, [peers.current(2 * pickup)], 0.010)
    assert published(sent) == [(True, False)]
    decisions, sent = feed(node, [peers.neighbour("R21", True, 0.0102)], 0.0102)
    trips = [d for d in decisions if isinstance(d, Trip)]
    assert [t.rule for t in trips] == [1]
    assert published(sent) == [(True, True)]


def test_downstream_fault_with_healthy_r23_leaves_the_trip_to_it(
        r12: tuple[RelayNode, Peers]) -> None:
    node, peers = r12
    node.start(0.0, 1.7e9)
    pickup = node.machine.active_group.pickup_a
    feed(node, [peers.current(2 * pickup)], 0.010)
    decisions, _ = feed(node, [peers.neighbour("R23", True, 0.0101),
                               peers.neighbour("R32", True, 0.0101)], 0.0101)
    assert any(isinstance(d, TripDelayed) for d in decisions)
    # R23 clears L23 within dt: R12's current falls before its delayed trip is due.
    decisions, sent = samples(node, peers, 2 * pickup, PROTECTION.coordination.clearing, 0.02)
    decisions += samples(node, peers, 0.0, 2 * PROTECTION.coordination.dt, 0.03)[0]
    assert not any(isinstance(d, Trip) for d in decisions)
    assert published(sent)[-1] == (True, False)
    assert not node.machine.picked_up


def test_downstream_fault_with_r23_silent_trips_by_rule_3(r12: tuple[RelayNode, Peers]) -> None:
    node, peers = r12
    node.start(0.0, 1.7e9)
    pickup = node.machine.active_group.pickup_a
    feed(node, [peers.current(2 * pickup)], 0.010)
    decisions, _ = feed(node, [peers.neighbour("R32", True, 0.0101)], 0.0101)
    assert not any(isinstance(d, Trip) for d in decisions)
    # Just short of the window nothing happens; the sample that ends it trips.
    almost, _ = samples(node, peers, 2 * pickup, PROTECTION.neighbour_window - 2 * SAMPLE, 0.02)
    assert not any(isinstance(d, Trip) for d in almost)
    decisions, sent = samples(node, peers, 2 * pickup, 3 * SAMPLE, 0.03)
    assert [d.rule for d in decisions if isinstance(d, Trip)] == [3]
    assert published(sent)[-1] == (True, True)


def test_the_protection_clock_is_the_sample_clock(r12: tuple[RelayNode, Peers]) -> None:
    """However late the samples arrive on the wall clock, a window of N samples is N periods."""
    node, peers = r12
    node.start(0.0, 1.7e9)
    pickup = node.machine.active_group.pickup_a
    decisions, _ = feed(node, [peers.current(2 * pickup)], 100.0)
    start = next(d.time for d in decisions if not isinstance(d, Trip))
    decisions = []
    for k in range(round(PROTECTION.neighbour_window / SAMPLE) + 2):
        decisions += feed(node, [peers.current(2 * pickup)], 100.0 + 10.0 * k)[0]
    trip = next(d for d in decisions if isinstance(d, Trip))
    assert trip.rule == 3
    assert trip.time - start == pytest.approx(PROTECTION.neighbour_window, abs=SAMPLE)


def test_reverse_current_does_not_pick_up(r12: tuple[RelayNode, Peers]) -> None:
    node, peers = r12
    node.start(0.0, 1.7e9)
    decisions, sent = feed(node, [peers.current(-3 * node.machine.active_group.pickup_a)], 0.01)
    assert decisions == [] and published(sent) == [(False, False)]


def test_a_stale_neighbour_counts_as_failed(r12: tuple[RelayNode, Peers]) -> None:
    node, peers = r12
    node.start(0.0, 1.7e9)
    feed(node, [peers.neighbour("R21", False, 0.0)], 0.0)
    tal = decode_frame(peers.neighbour("R21", False, 0.001)).pdu.time_allowed_to_live / 1000
    out = node.poll(0.001 + tal + 0.001, 1.7e9)
    assert any(w.kind == "stale" for w in out.wire)
    assert node.status()["stale_streams"] == [node.wiring.neighbours[0].stream.gocb_ref]


def test_a_trip_due_on_the_sample_that_drops_off_still_reaches_the_wire(
        r12: tuple[RelayNode, Peers]) -> None:
    """Rule 2's dt ends between two samples and the next one is below drop-off: the trip
    that fell due is sealed in, so the status published for that sample says trip."""
    node, peers = r12
    node.start(0.0, 1.7e9)
    pickup = node.machine.active_group.pickup_a
    decisions, _ = feed(node, [peers.current(2 * pickup)], 0.010)
    armed_at = next(d.time for d in decisions)
    feed(node, [peers.neighbour("R23", True, 0.0101), peers.neighbour("R32", True, 0.0101)],
         0.0101)
    before = round(PROTECTION.coordination.dt / SAMPLE) - 1
    samples(node, peers, 2 * pickup, before * SAMPLE, 0.02)
    assert node.gate.time < armed_at + PROTECTION.coordination.dt  # not yet due
    peers.mu.skip(1)  # the next sample comes after the deadline
    decisions, sent = feed(node, [peers.current(0.0)], 0.05)
    assert [d.rule for d in decisions if isinstance(d, Trip)] == [2]
    assert published(sent)[-1] == (True, True)


def test_the_sample_clock_reads_the_first_samples_smpcnt(r12: tuple[RelayNode, Peers]) -> None:
    """A merging unit that numbers its samples by the instant they were measured puts the
    relay's clock on the same time axis (the grid's sample n is measured at n / rate)."""
    node, peers = r12
    node.start(0.0, 1.7e9)
    peers.mu.skip(7)
    feed(node, [peers.current(10.0)], 0.0)
    assert node.gate.time == pytest.approx(7 * SAMPLE)
    feed(node, [peers.current(10.0)], 0.0)
    assert node.gate.time == pytest.approx(8 * SAMPLE)


def test_a_relay_started_while_the_grid_runs_takes_the_whole_seconds_from_it(
        r12: tuple[RelayNode, Peers]) -> None:
    """smpCnt wraps every second: a relay the fleet restarted at model time 2.3 s, whose
    first sample carries smpCnt 7, is at 2 s + 7 samples, not at 7 samples."""
    node, peers = r12
    node.gate.model_hint = 2.3
    node.start(0.0, 1.7e9)
    peers.mu.skip(7)
    feed(node, [peers.current(10.0)], 0.0)
    assert node.gate.time == pytest.approx(2 + 7 * SAMPLE)
    feed(node, [peers.current(10.0)], 0.0)
    assert node.gate.time == pytest.approx(2 + 8 * SAMPLE)


def test_every_asdu_of_a_frame_is_a_sample_at_its_own_time(scd: Any) -> None:
    """A merging unit whose SCL gives noASDU 4 packs four samples per frame: the relay runs
    its protection on each, at each one's smpCnt, so it picks up on the third sample of a
    frame at that sample's time, not at the frame's first or last."""
    wiring = wiring_of(scd, "R12")
    stream = replace(wiring.measurement.stream, no_asdu=4)
    wiring = replace(wiring, measurement=replace(wiring.measurement, stream=stream))
    node = RelayNode(wiring, r12_groups(), PROTECTION, bytes.fromhex("020000000012"))
    peers = Peers(scd, wiring)
    node.start(0.0, 1.7e9)
    pickup = node.machine.active_group.pickup_a
    def sample(amps: float) -> bytes | None:
        values = [0] * peers.channels
        values[peers.channel] = round(amps * 1000)
        return peers.mu.sample(tuple(values))

    made = [sample(a) for a in (10.0, 10.0, 10.0, 10.0, 10.0, 10.0, 2 * pickup, 2 * pickup)]
    frames = [f for f in made if f is not None]
    assert len(frames) == 2
    decisions, _ = feed(node, frames, 0.01)
    (pick,) = [d for d in decisions if isinstance(d, Pickup)]
    last = sv_decode(frames[-1]).asdus[-1].smp_cnt
    assert node.last_smp_cnt == last
    assert pick.time == pytest.approx(node.gate.time - SAMPLE)  # the 7th of 8 samples


def test_a_frame_announcing_another_smp_rate_never_turns_the_clock_back(
        r12: tuple[RelayNode, Peers]) -> None:
    """A stream's smpRate is fixed. A damaged frame that announces another one moves the
    protection's clock one sample on at the stream's rate, and raises nothing (it used to
    turn the clock back, and the machine refused the time)."""
    node, peers = r12
    peers.mu.announce_rate = True
    node.start(0.0, 1.7e9)
    feed(node, [peers.current(10.0) for _ in range(3)], 0.01)
    before = node.gate.time
    frame = sv_decode(peers.current(10.0))
    (asdu,) = frame.asdus
    h = frame.header
    damaged = sv_encode((replace(asdu, smp_rate=asdu.smp_rate + 4),), h.dst, h.src, h.appid,
                        h.vlan_id, h.vlan_priority)
    feed(node, [damaged], 0.02)
    assert node.gate.time == pytest.approx(before + SAMPLE)
    feed(node, [peers.current(10.0)], 0.03)
    assert node.gate.time == pytest.approx(before + 2 * SAMPLE)
