"""R12 as a whole IED without I/O: real frames in (its neighbours' GOOSE, its merging unit's
SV), decisions and its own status GOOSE out. Protection time is the SV sample clock: one
sample is one period of the SCD's smpRate, whatever the wall clock does."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import pytest

from ied._accel import fast
from ied.data import Data
from ied.goose.pdu import decode_frame
from ied.goose.publisher import GoosePublisher
from ied.protection.events import Pickup, Trip, TripDelayed
from ied.protection.groups import GridCondition
from ied.relay.node import HEALTH_ALARM, HEALTH_OK, NOTHING, RelayNode
from ied.relay.silence import SilentWindow
from ied.runtime.pacing import origin_in
from ied.scl.loader import load
from ied.scl.naming import DataSetNames
from ied.security.extension import verify
from ied.security.keys import Key, KeyRing, KeyStore
from ied.security.mac import HMAC_SHA256_128
from ied.security.provision import provision_keystore
from ied.sv.pdu import decode_frame as sv_decode
from ied.sv.pdu import encode_frame as sv_encode
from ied.sv.publisher import SvPublisher
from tests.relay.peers import PROTECTION, SCD, UTC, Peers, r12_groups, wiring_of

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
    # R21's pickup is taken at R12's next sample (ied.relay.inbox), not when it arrives
    decisions, sent = feed(node, [peers.neighbour("R21", True, 0.0102)], 0.0102)
    assert decisions == [] and sent == []
    decisions, sent = feed(node, [peers.current(2 * pickup)], 0.0103)
    trips = [d for d in decisions if isinstance(d, Trip)]
    assert [t.rule for t in trips] == [1]
    assert trips[0].time == pytest.approx(node.gate.time)
    assert published(sent) == [(True, True)]


def test_downstream_fault_with_healthy_r23_leaves_the_trip_to_it(
        r12: tuple[RelayNode, Peers]) -> None:
    node, peers = r12
    node.start(0.0, 1.7e9)
    pickup = node.machine.active_group.pickup_a
    feed(node, [peers.current(2 * pickup)], 0.010)
    decisions, _ = feed(node, [peers.neighbour("R23", True, 0.0101),
                               peers.neighbour("R32", True, 0.0101),
                               peers.current(2 * pickup)], 0.0101)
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


def test_a_failed_silent_relay_sends_and_logs_nothing_and_speaks_again_after(
        scd: Any) -> None:
    """Table V's failed relay on one fleet: in its window its machine runs (a fault trips
    it by rule 3), but no frame and no decision leave it; at the window's first sample after
    it publishes the state it is in then."""
    wiring = wiring_of(scd, "R12")
    node = RelayNode(wiring, r12_groups(), PROTECTION, bytes.fromhex("020000000012"),
                     silent=[SilentWindow(0.05, 0.2)])
    peers = Peers(scd, wiring)
    assert published(node.start(0.0, UTC).frames)  # heard before its window
    samples(node, peers, 10.0, 0.05, 0.01)
    pickup = node.machine.active_group.pickup_a
    out = node.receive(peers.current(2 * pickup), 0.06, UTC)  # the window's first sample
    assert out.frames == [] and out.decisions == []
    assert [n.event for n in out.notes] == ["relay silent"]
    decisions, sent = samples(node, peers, 2 * pickup, 0.05, 0.07)
    assert node.machine.tripped  # by rule 3: no neighbour picked up
    assert decisions == [] and sent == []
    assert node.poll(10.0, UTC).frames == []  # nor a retransmission
    decisions, sent = samples(node, peers, 0.0, 0.2 - node.gate.time - SAMPLE, 0.2)
    assert sent == [] and node.status()["silent"]
    out = node.receive(peers.current(0.0), 0.3, UTC)  # t = 0.2: the window is over
    assert [n.event for n in out.notes] == ["relay speaking"]
    assert published(out.frames) == [(False, False)]
    assert not node.status()["silent"]


def test_a_relay_silent_from_the_start_is_never_heard(scd: Any) -> None:
    wiring = wiring_of(scd, "R12")
    node = RelayNode(wiring, r12_groups(), PROTECTION, bytes.fromhex("020000000012"),
                     silent=[SilentWindow(0.0)])
    peers = Peers(scd, wiring)
    assert node.start(0.0, UTC).frames == []
    pickup = node.machine.active_group.pickup_a
    decisions, sent = samples(node, peers, 2 * pickup, 0.1, 0.01)
    assert node.machine.tripped and decisions == [] and sent == []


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


def test_a_line_is_out_of_service_only_once_both_its_breakers_are_open(
        r12: tuple[RelayNode, Peers]) -> None:
    """One end open leaves the line live from the other, perhaps still faulted (Table V's
    failed relay): the relay keeps the condition, and its group, of before."""
    node, _ = r12
    grid = node.wiring.grid
    assert grid is not None
    publisher = GoosePublisher(grid.stream, bytes(6))

    def condition(open_relays: set[str], now: float) -> GridCondition:
        values = [Data("boolean", True)] * (len(grid.breakers) + len(grid.sources))
        for entry, _, relay in grid.breakers:
            if relay in open_relays:
                values[entry] = Data("boolean", False)
        feed(node, [publisher.change(tuple(values), now, 1.7e9 + now)], now)
        return node.machine.condition

    assert {line for _, line, relay in grid.breakers if relay in ("R25", "R52")} == {"L25"}
    assert condition({"R52"}, 0.01) == GridCondition()
    assert condition({"R52", "R25"}, 0.02) == GridCondition.of(["L25"])
    assert node.status()["condition"] == {"lines_out": ["L25"], "sources_out": []}


def test_a_status_notes_the_sample_it_was_made_on_and_one_between_samples_the_next(
        r12: tuple[RelayNode, Peers]) -> None:
    """A pickup is made on its sample; a group change on a grid condition between two
    samples belongs to the next, since this one's mark may already have let the simulator
    run on (docs/pacing.md, rule 7)."""
    node, peers = r12
    grid = node.wiring.grid
    assert grid is not None
    node.start(0.0, 1.7e9)
    samples(node, peers, 0.0, 3 * SAMPLE, 0.003)
    rate, last = node.gate.clock_rate, node.gate.last_smp_cnt
    assert rate is not None and last is not None
    values = [Data("boolean", True)] * (len(grid.breakers) + len(grid.sources))
    for entry, _, relay in grid.breakers:
        if relay in ("R25", "R52"):
            values[entry] = Data("boolean", False)
    group = node.machine.active_group.number
    _, sent = feed(node, [GoosePublisher(grid.stream, bytes(6)).change(
        tuple(values), 0.0035, 1.7e9)], 0.0035)
    assert node.machine.active_group.number != group and sent  # a new status, between samples
    assert origin_in(node.gate.mark, node.status_sent) == (last + 1) % rate
    samples(node, peers, 2 * node.machine.active_group.pickup_a, SAMPLE, 0.004)
    assert node.machine.picked_up
    assert origin_in(node.gate.mark, node.status_sent) == node.gate.last_smp_cnt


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


def keyed_r12(scd: Any) -> tuple[RelayNode, Peers, KeyStore]:
    """R12 given a key file for every control block of the SCD (as `ied fleet --keys`),
    and peers that sign with it."""
    names = DataSetNames.from_document(scd)
    keys = provision_keystore([*names.goose, *names.sv], HMAC_SHA256_128, seed="test")
    wiring = wiring_of(scd, "R12")
    node = RelayNode(wiring, r12_groups(), PROTECTION, bytes.fromhex("020000000012"),
                     keys=keys)
    peers = Peers(scd, wiring)
    peers.mu.keys = keys.ring(wiring.measurement.stream.sv_id)
    for name, publisher in peers.goose.items():
        publisher.keys = keys.ring(wiring_of(scd, name).status.gocb_ref)
    return node, peers, keys


def as_the_daemon(node: RelayNode, frame: bytes, now: float) -> Any:
    """What `ied relay` does with a frame: its at-rest taker first where there is one."""
    taker = node.at_rest_taker()
    node.gate.now, node.gate.utc = now, 1.7e9 + now
    return NOTHING if taker is not None and taker(frame) else node.receive(frame, now,
                                                                           node.gate.utc)


def test_with_keys_r12_signs_its_status_and_requires_tags_on_all_it_hears(scd: Any) -> None:
    node, _, keys = keyed_r12(scd)
    status = node.start(0.0, 1.7e9).frames[0]
    assert verify(status, keys.ring(node.wiring.status.gocb_ref), 0.0) is None
    subscribed = [n.stream.gocb_ref for n in node.wiring.neighbours]
    assert node.authenticated() == sorted({
        node.wiring.status.gocb_ref, *subscribed, node.wiring.grid.stream.gocb_ref,  # type: ignore[union-attr]
        node.wiring.measurement.stream.sv_id})


def test_a_relay_requiring_tags_rejects_forged_and_untagged_samples_even_at_rest(
        scd: Any) -> None:
    """At rest, a relay's samples are taken in C past the subscriber (where built); with a
    tag required the C taker checks each tag first, so a forger's untagged or wrongly keyed
    frame moves nothing: not the sample clock, not the current, no pickup."""
    node, peers, _ = keyed_r12(scd)
    node.start(0.0, 1.7e9)
    for i in range(1, 6):
        out = as_the_daemon(node, peers.current(10.0), i * SAMPLE)
        assert out.wire == []
        if i > 1 and fast is not None:
            assert out is NOTHING  # a valid tag at rest: taken in C
    assert node.sv_in.counts == {"accepted:sample": 5}
    before = (node.gate.last_smp_cnt, node.gate.current, node.gate.time)
    stream = node.wiring.measurement.stream
    wrong_key = KeyRing(HMAC_SHA256_128, {1: Key(1, b"\x55" * 32)})

    def forged(amps: float, keys: KeyRing | None) -> bytes:
        """The merging unit's next sample, as a forger without its key makes it."""
        values = [0] * peers.channels
        values[peers.channel] = round(amps * 1000)
        frame = SvPublisher(stream, bytes(6), first_sample=peers.mu.smp_cnt,
                            keys=keys).sample(tuple(values), utc=UTC)
        assert frame is not None
        return frame

    above = 3 * r12_groups().fallback.pickup_a
    for frame, reason in ((forged(20.0, None), "auth-missing"),       # at rest: C would take
                          (forged(20.0, wrong_key), "auth-bad-mac"),  # these two
                          (forged(above, wrong_key), "auth-bad-mac")):
        out = as_the_daemon(node, frame, 6 * SAMPLE)
        assert [(e.kind, e.reason) for e in out.wire] == [("rejected", reason)]
        assert out.decisions == []
        assert (node.gate.last_smp_cnt, node.gate.current, node.gate.time) == before
    assert node.sv_in.counts == {"accepted:sample": 5, "rejected:auth-missing": 1,
                                 "rejected:auth-bad-mac": 2}
    out = as_the_daemon(node, peers.current(10.0), 6 * SAMPLE)  # the real next sample
    assert out.wire == [] and node.gate.last_smp_cnt == (before[0] + 1) % stream.smp_rate


def test_the_at_rest_tag_check_judges_the_key_on_utc(scd: Any) -> None:
    """The C taker hands its tag check only `now`: the key's validity is judged at the
    wake-up's UTC reading, `gate.utc`. A key that has run out by then leaves the sample to
    `receive`, which rejects it as expired; the communication clock, near 0, would have
    found the key valid."""
    wiring = wiring_of(scd, "R12")
    sv_id = wiring.measurement.stream.sv_id
    ends = UTC + 10.0
    ring = KeyRing(HMAC_SHA256_128, {1: Key(1, b"\x42" * 32, valid_until=ends)})
    node = RelayNode(wiring, r12_groups(), PROTECTION, bytes.fromhex("020000000012"),
                     keys=KeyStore({sv_id: ring}))
    peers = Peers(scd, wiring)
    peers.mu.keys = ring

    def fed(now: float, utc: float) -> Any:
        taker = node.at_rest_taker()
        node.gate.now, node.gate.utc = now, utc
        frame = peers.current(10.0)
        return NOTHING if taker is not None and taker(frame) else node.receive(frame, now, utc)

    node.start(0.0, ends - 1.0)
    for i in range(1, 6):
        out = fed(i * SAMPLE, ends - 1.0 + i * SAMPLE)
        assert out.wire == []
        if i > 1 and fast is not None:
            assert out is NOTHING  # valid at UTC: taken in C
    node.poll(6 * SAMPLE, ends + 6 * SAMPLE)  # UTC is past the key's end
    out = fed(7 * SAMPLE, ends + 7 * SAMPLE)
    assert [(e.kind, e.reason) for e in out.wire] == [("rejected", "auth-key-expired")]
    assert node.sv_in.counts == {"accepted:sample": 5, "rejected:auth-key-expired": 1}
