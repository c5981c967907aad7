"""GOOSE supervision in C (goose_supervise) against the reference
(GooseSubscriber.supervise_reference): the same frames and timer polls, in any order, give the
same events, counts and stream state, counters past 64 bits included (the reference decides
those)."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ied._accel import WHY_PYTHON, fast
from ied.data import Data, UtcTime
from ied.goose.pdu import GoosePdu, encode_frame
from ied.goose.stream import GooseStreamConfig
from ied.goose.subscriber import GooseSubscriber
from tests.supervision_twins import (
    as_reference,
    receive_without_reference,
    replay_on_both,
    timed,
)

pytestmark = pytest.mark.skipif(fast is None, reason=f"C against Python: {WHY_PYTHON}")

SRC = bytes.fromhex("020000000001")
STREAMS = [
    GooseStreamConfig(dst_mac=bytes.fromhex("010ccd010001"), appid=0x1001, gocb_ref="A/LLN0$GO$g",
                      dat_set="A/LLN0$ds", conf_rev=1, num_entries=1),
    GooseStreamConfig(dst_mac=bytes.fromhex("010ccd010001"), appid=0x1001, gocb_ref="B/LLN0$GO$g",
                      dat_set="B/LLN0$ds", conf_rev=3),
    GooseStreamConfig(dst_mac=bytes.fromhex("010ccd010002"), appid=0x1002, gocb_ref="C/LLN0$GO$g",
                      dat_set="C/LLN0$ds", conf_rev=1),
]
ADDRESSES = [(s.dst_mac, s.appid) for s in STREAMS] + [(bytes.fromhex("010ccd0100ff"), 0x10FF)]
COUNTER = (st.integers(0, 6) | st.integers(2**32 - 3, 2**32 + 1) | st.integers(0, 2**32 - 1)
           | st.integers(2**63 - 1, 2**64 - 1))

SMALL = st.integers(0, 6)


@st.composite
def frames(draw: st.DrawFn) -> tuple[tuple[bytes, int], GoosePdu, bool]:
    """Mostly frames a subscribed stream accepts or supervises (its address, gocbRef, datSet
    and confRev), some with one of those wrong, counters near each other and near the wrap."""
    index = draw(st.integers(0, len(ADDRESSES) - 1))
    config = STREAMS[min(index, len(STREAMS) - 1)]
    consistent = draw(st.integers(0, 9)) < 8
    pdu = GoosePdu(
        gocb_ref=config.gocb_ref if consistent else draw(st.sampled_from(
            ["A/LLN0$GO$g", "B/LLN0$GO$g", "X/LLN0$GO$g"])),
        time_allowed_to_live=draw(st.integers(0, 100) | st.integers(0, 2**32)),
        dat_set=config.dat_set if consistent else draw(st.sampled_from(["A/LLN0$ds", "x"])),
        t=UtcTime(draw(st.integers(100, 102)), draw(st.sampled_from([0, 1, 2**24 - 1])), 0x0A),
        st_num=draw(st.integers(1, 3) | COUNTER), sq_num=draw(SMALL | COUNTER),
        conf_rev=config.conf_rev if consistent else draw(st.sampled_from([1, 3, 2])),
        all_data=tuple(Data("boolean", True) for _ in range(draw(st.integers(0, 2))
                                                              if not consistent else 1)),
        simulation=draw(st.integers(0, 9)) == 0,
    )
    return ADDRESSES[index], pdu, draw(st.integers(0, 9)) == 0


steps = st.lists(st.tuples(st.floats(0, 0.2), frames() | st.none()), max_size=40)


def _state(sub: GooseSubscriber) -> list[tuple[object, ...]]:
    return [(s.st_num, s.sq_num, s.t, s.deadline, s.stale)  # type: ignore[attr-defined]
            for s in sub._states]


@settings(max_examples=500, deadline=None)
@given(steps, st.booleans())
def test_fast_and_reference_supervision_agree(sequence: list[tuple[float, object]],
                                              simulation_mode: bool) -> None:
    def to_frame(spec: object) -> bytes:
        (dst, appid), pdu, sbit = spec  # type: ignore[misc]
        return encode_frame(pdu, dst, SRC, appid, simulation_bit=sbit)

    replay_on_both(GooseSubscriber(STREAMS, simulation_mode=simulation_mode),
                   as_reference(GooseSubscriber(STREAMS, simulation_mode=simulation_mode)),
                   timed(sequence, to_frame), _state)


def test_the_fast_path_is_the_one_a_subscriber_takes() -> None:
    pdu = GoosePdu("C/LLN0$GO$g", 100, "C/LLN0$ds", UtcTime(100, 0, 10), 1, 0, 1, ())
    dst, appid = ADDRESSES[2]
    events = receive_without_reference(GooseSubscriber(STREAMS),
                                       encode_frame(pdu, dst, SRC, appid))
    assert [e.reason for e in events] == ["first"]


def test_every_supervision_outcome_agrees() -> None:
    """A scripted sequence through every row of the supervision table, both paths."""
    config = STREAMS[2]
    dst, appid = ADDRESSES[2]

    def frame(st_num: int, sq_num: int, seconds: int, tal: int = 100) -> bytes:
        pdu = GoosePdu(config.gocb_ref, tal, config.dat_set, UtcTime(seconds, 0, 10), st_num,
                       sq_num, 1, ())
        return encode_frame(pdu, dst, SRC, appid)

    script = [frame(5, 0, 100), frame(5, 1, 100), frame(5, 1, 100), frame(5, 0, 100),
              frame(5, 0, 101), frame(5, 3, 100), frame(6, 0, 102), frame(9, 0, 103),
              frame(2, 0, 104), frame(1, 0, 104), frame(2**32 - 1, 0, 105), frame(1, 0, 106),
              frame(3, 0, 105)]
    fast, ref = GooseSubscriber([config]), as_reference(GooseSubscriber([config]))
    times = [0.01 * (i + 1) for i in range(len(script))]
    replay_on_both(fast, ref, [*zip(times, script, strict=True), (times[-1] + 1.0, None),
                               (times[-1] + 1.1, frame(2, 0, 107))], _state)
    assert set(fast.counts) == {
        "accepted:first", "accepted:retransmission", "rejected:duplicate",
        "rejected:out-of-order", "restart:sqnum-reset", "accepted:new-state",
        "rejected:replay", "missed-change:stnum-gap", "restart:stnum-reset",
        "stale:tal-expired", "recovered:frame-after-stale", "rejected:stnum-ahead-older-t"}
