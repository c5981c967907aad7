"""SV supervision in C (sv_supervise) against the reference (SvSubscriber.supervise_reference):
the same frames and timer polls, in any order, give the same events, counts and stream state."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ied._accel import WHY_PYTHON, fast
from ied.sv.pdu import SvAsdu, encode_frame
from ied.sv.stream import SvStreamConfig
from ied.sv.subscriber import SvSubscriber
from tests.supervision_twins import (
    as_reference,
    receive_without_reference,
    replay_on_both,
    timed,
)

pytestmark = pytest.mark.skipif(fast is None, reason=f"C against Python: {WHY_PYTHON}")

SRC = bytes.fromhex("020000000004")
STREAMS = [
    SvStreamConfig(dst_mac=bytes.fromhex("010ccd040001"), appid=0x4001, sv_id="MU01",
                   conf_rev=1, smp_rate=4000),
    SvStreamConfig(dst_mac=bytes.fromhex("010ccd040001"), appid=0x4001, sv_id="MU02",
                   conf_rev=7, smp_rate=80),
    SvStreamConfig(dst_mac=bytes.fromhex("010ccd040002"), appid=0x4002, sv_id="MU03",
                   conf_rev=1, smp_rate=4800),
]
ADDRESSES = [(s.dst_mac, s.appid) for s in STREAMS] + [(bytes.fromhex("010ccd0400ff"), 0x40FF)]

asdus = st.builds(
    SvAsdu, sv_id=st.sampled_from(["MU01", "MU02", "MU03", "other"]),
    smp_cnt=st.integers(0, 20) | st.integers(3990, 4799) | st.integers(0, 65535),
    conf_rev=st.sampled_from([1, 7, 2]), smp_synch=st.integers(0, 2),
    samples=st.just(((5, 0), (-3, 1))), smp_rate=st.none() | st.sampled_from([0, 80, 4000]))
frames = st.tuples(st.sampled_from(ADDRESSES), st.lists(asdus, min_size=1, max_size=3),
                   st.booleans())
steps = st.lists(st.tuples(st.floats(0, 0.05), frames | st.none()), max_size=40)


def _state(sub: SvSubscriber) -> list[tuple[object, ...]]:
    return [(s.smp_cnt, s.deadline, s.stale) for s in sub._states]  # type: ignore[attr-defined]


@settings(max_examples=400, deadline=None)
@given(steps, st.booleans())
def test_fast_and_reference_supervision_agree(sequence: list[tuple[float, object]],
                                              simulation_mode: bool) -> None:
    def to_frame(spec: object) -> bytes:
        (dst, appid), parts, sbit = spec  # type: ignore[misc]
        return encode_frame(tuple(parts), dst, SRC, appid, simulation_bit=sbit)

    def subscriber() -> SvSubscriber:
        return SvSubscriber(STREAMS, simulation_mode=simulation_mode, min_loss_timeout=0.01)

    replay_on_both(subscriber(), as_reference(subscriber()), timed(sequence, to_frame), _state)


def test_the_fast_path_is_the_one_a_subscriber_takes() -> None:
    raw = encode_frame((SvAsdu("MU01", 0, 1, 0, ((1, 0),)),), STREAMS[0].dst_mac, SRC,
                       STREAMS[0].appid)
    assert [e.kind for e in receive_without_reference(SvSubscriber(STREAMS), raw)] == ["accepted"]
