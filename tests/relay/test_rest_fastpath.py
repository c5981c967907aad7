"""The relay's at-rest sample in C (RelayNode.at_rest_taker) against the reference
(RelayNode.receive): two R12 nodes, one offering every frame to its taker first as the
daemon does and one never, fed the same frames (in sequence, repeated, skipped, of bad
quality, above pickup, from the wrong stream, damaged, forged) must show the same outputs,
counters, sample clock and status; also when the merging unit's stream requires a tag,
which the C taker checks through the reference's tag check before it takes a sample."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ied._accel import WHY_PYTHON, fast
from ied.relay.node import NOTHING, RelayNode
from ied.security.keys import Key, KeyRing
from ied.security.mac import HMAC_SHA256_128
from ied.security.provision import provision_keystore
from ied.sv.publisher import SvPublisher
from tests.relay.peers import PROTECTION, UTC, Peers, r12_groups, wiring_of

pytestmark = pytest.mark.skipif(fast is None, reason=f"C against Python: {WHY_PYTHON}")

SAMPLE = 1 / 4800
PICKUP = r12_groups().fallback.pickup_a
AMPS = st.sampled_from([0.0, 12.5, PICKUP * 0.5, PICKUP, PICKUP + 0.001, PICKUP * 3,
                        -PICKUP * 2])
QUALITY = st.sampled_from([0, 0, 0, 1, 2, 0x800])
STEP = st.one_of(
    st.tuples(st.just("sample"), AMPS, QUALITY, st.sampled_from([1, 1, 1, 1, 0, 2, 7])),
    st.tuples(st.just("neighbour"), st.sampled_from(["R21", "R23", "R32"]), st.booleans()),
    st.tuples(st.just("wait"), st.floats(0.0, 0.2)),
    st.tuples(st.just("damaged"), st.integers(0, 200), st.integers(1, 255)),
    st.tuples(st.just("forged"), AMPS),
)
WRONG_KEY = KeyRing(HMAC_SHA256_128, {1: Key(1, b"\x55" * 32)})


def nodes(scd: Any, announced_rate: int | None = None, secured: bool = False
          ) -> tuple[RelayNode, RelayNode, Peers]:
    """Two R12s (to feed through `fed`, and the reference), and their peers; the merging unit
    announces `announced_rate` if given; `secured`: its stream requires a tag, and it signs."""
    wiring = wiring_of(scd, "R12")
    mu = wiring.measurement.stream
    keys = provision_keystore([mu.sv_id], HMAC_SHA256_128, seed="test") if secured else None
    fast, reference = (RelayNode(wiring, r12_groups(), PROTECTION, bytes.fromhex("020000000012"),
                                 keys=keys) for _ in range(2))
    peers = Peers(scd, wiring)
    if announced_rate is not None:
        peers.mu = SvPublisher(replace(mu, smp_rate=announced_rate), bytes(6),
                               announce_rate=True)
    peers.mu.keys = keys.ring(mu.sv_id) if keys else None
    return fast, reference, peers


def fed(node: RelayNode, frame: bytes, now: float) -> Any:
    """What the relay daemon does with a frame: its taker first, then the node."""
    taker = node.at_rest_taker()
    assert taker is not None
    node.gate.now, node.gate.utc = now, 1.7e9 + now
    return NOTHING if taker(frame) else node.receive(frame, now, node.gate.utc)


def seen(node: RelayNode, out: Any) -> tuple[Any, ...]:
    gate = node.gate
    state = node._rest_state
    return (out.frames, out.decisions, out.wire, gate.count, gate.last_smp_cnt, gate.time,
            gate.current, node.sv_in.counts, state.smp_cnt, state.deadline, state.stale,
            node.status())


def frames_for(peers: Peers, step: tuple[Any, ...]) -> list[bytes]:
    kind = step[0]
    if kind == "sample":
        _, amps, quality, advance = step
        values = [0] * peers.channels
        values[peers.channel] = round(amps * 1000)
        qualities = [0] * peers.channels
        qualities[peers.channel] = quality
        frames = []
        for _ in range(max(advance, 1)):
            frame = peers.mu.sample(tuple(values), tuple(qualities), utc=UTC)
            assert frame is not None
            frames.append(frame)
        if advance == 0:          # the same smpCnt again: a duplicate
            return [frames[0], frames[0]]
        return frames[-1:] if advance > 1 else frames   # a gap of advance - 1
    if kind == "forged":  # the next sample, under a key the relay does not have
        mu = peers.mu
        values = [0] * peers.channels
        values[peers.channel] = round(step[1] * 1000)
        frame = SvPublisher(mu.config, bytes(6), announce_rate=mu.announce_rate,
                            first_sample=mu.smp_cnt, keys=WRONG_KEY).sample(tuple(values),
                                                                             utc=UTC)
        assert frame is not None
        return [frame]
    if kind == "damaged":
        _, at, xor = step
        frame = bytearray(peers.current(0.0))
        frame[at % len(frame)] ^= xor
        return [bytes(frame)]
    return []


@settings(max_examples=100, deadline=None, print_blob=True)
@given(steps=st.lists(STEP, max_size=40), announced=st.sampled_from([None, 1000, 4800]),
       secured=st.booleans())
def test_at_rest_samples_in_c_leave_everything_as_the_reference_does(
        scd: Any, steps: list[tuple[Any, ...]], announced: int | None, secured: bool) -> None:
    fast, reference, peers = nodes(scd, announced, secured)
    now = 0.0
    assert seen(fast, fast.start(now, 1.7e9)) == seen(reference, reference.start(now, 1.7e9))
    for step in steps:
        now += SAMPLE
        if step[0] == "wait":
            now += step[1]
            inputs: list[bytes | None] = [None]
        elif step[0] == "neighbour":
            inputs = [peers.neighbour(step[1], step[2], now)]
        else:
            inputs = list(frames_for(peers, step))
        for frame in inputs:
            results = []
            for node in (fast, reference):
                try:
                    if frame is None:
                        out = node.poll(now, 1.7e9 + now)
                    elif node is fast:
                        out = fed(node, frame, now)
                    else:
                        out = node.receive(frame, now, 1.7e9 + now)
                    results.append(seen(node, out))
                except ValueError as exc:  # e.g. a damaged smpRate turns the clock back
                    results.append(("raised", str(exc)))
            assert results[0] == results[1], step
            if results[0][0] == "raised":
                return
    now += SAMPLE
    assert seen(fast, fast.poll(now, 1.7e9)) == seen(reference, reference.poll(now, 1.7e9))


def test_a_steady_current_below_pickup_is_taken_in_c_and_marked(scd: Any) -> None:
    fast, _, peers = nodes(scd)
    mark = fast.gate.mark  # the node's own until a daemon puts its file there
    fast.start(0.0, 1.7e9)
    results = [fed(fast, peers.current(10.0), i * SAMPLE) for i in range(50)]
    assert results[0] is not NOTHING          # the first sample starts the stream: Python
    assert all(r is NOTHING for r in results[1:])
    assert int.from_bytes(mark[:4], "little") == fast.gate.last_smp_cnt + 1
    assert fast.gate.count == 49 and fast.sv_in.counts["accepted:sample"] == 50
    above = fed(fast, peers.current(3 * PICKUP), 50 * SAMPLE)
    assert above is not NOTHING and [type(d).__name__ for d in above.decisions] == ["Pickup"]


def test_with_a_tag_required_a_valid_sample_is_taken_in_c_and_a_forged_one_is_not(
        scd: Any) -> None:
    fast, _, peers = nodes(scd, secured=True)
    fast.start(0.0, 1.7e9)
    results = [fed(fast, peers.current(10.0), i * SAMPLE) for i in range(20)]
    assert all(r is NOTHING for r in results[1:])
    (forged,) = frames_for(peers, ("forged", 10.0))
    out = fed(fast, forged, 20 * SAMPLE)
    assert [(e.kind, e.reason) for e in out.wire] == [("rejected", "auth-bad-mac")]
    assert fast.sv_in.counts == {"accepted:sample": 20, "rejected:auth-bad-mac": 1}
