"""The C fast path for SV must agree with the pure-Python reference: where the reference
rejects, the fast path declines (None); where it answers, it answers the same ASDUs."""

from __future__ import annotations

import random

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ied._accel import WHY_PYTHON, fast
from ied.ber import DecodeError
from ied.ethernet import parse_header
from ied.sv import pdu as sv

pytestmark = pytest.mark.skipif(fast is None, reason=f"C against Python: {WHY_PYTHON}")

DST, SRC = bytes.fromhex("010ccd040001"), bytes.fromhex("020000000001")
ascii_text = st.text(st.characters(min_codepoint=32, max_codepoint=126), max_size=40)
asdus = st.builds(
    sv.SvAsdu, sv_id=ascii_text, smp_cnt=st.integers(0, 65535),
    conf_rev=st.integers(0, 2**32 - 1), smp_synch=st.integers(0, 255),
    samples=st.lists(st.tuples(st.integers(-(2**31), 2**31 - 1), st.integers(0, 2**32 - 1)),
                     max_size=8).map(tuple),
    dat_set=st.none() | ascii_text, smp_rate=st.none() | st.integers(0, 65535),
    smp_mod=st.none() | st.integers(0, 65535))


def check_frame_agreement(frame: bytes) -> None:
    """The whole-frame fast path (header and savPdu in one call) against the reference."""
    try:
        expected = sv.decode_l2(frame[:6], frame[6:12], frame[12:])
    except DecodeError as exc:
        assert fast.decode_sv_frame(frame) is None, exc
        return
    answer = fast.decode_sv_frame(frame)
    if answer is not None:
        assert answer == expected and type(answer.header) is type(expected.header)


def check_agreement(frame: bytes) -> None:
    check_frame_agreement(frame)
    rest = frame[12:]
    try:
        header = parse_header(None, None, rest)
    except DecodeError:
        return
    start, stop = header.apdu_start, header.apdu_stop
    try:
        expected = sv.decode_pdu_reference(rest, start, stop)
    except DecodeError as exc:
        assert fast.decode_sv_apdu(rest, start, stop) is None, exc
        return
    answer = fast.decode_sv_apdu(rest, start, stop)
    if answer is not None:
        assert (answer, None) == expected


@settings(max_examples=300, deadline=None)
@given(st.lists(asdus, min_size=1, max_size=3).map(tuple), st.data())
def test_decoders_agree_on_frames_and_mutations(frames: tuple[sv.SvAsdu, ...],
                                                draw: st.DataObject) -> None:
    frame = sv.encode_frame(frames, DST, SRC, 0x4001, 20)
    assert sv.decode_frame(frame).asdus == frames
    assert fast.decode_sv_frame(frame) is not None  # the common case takes the fast path
    check_agreement(frame)
    mutated = bytearray(frame)
    for _ in range(draw.draw(st.integers(1, 4))):
        mutated[draw.draw(st.integers(16, len(frame) - 1))] = draw.draw(st.integers(0, 255))
    check_agreement(bytes(mutated[: draw.draw(st.integers(16, len(frame)))]))


def test_decoders_agree_on_random_bytes() -> None:
    rng = random.Random(92)
    for _ in range(5000):
        body = bytes(rng.getrandbits(8) for _ in range(rng.randrange(0, 80)))
        length = (len(body) + 10).to_bytes(2, "big")
        check_agreement(DST + SRC + b"\x88\xba\x40\x01" + length + b"\x00\x00\x00\x00"
                        + b"\x60" + bytes([len(body)]) + body)
