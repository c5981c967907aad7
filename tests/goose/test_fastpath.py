"""The C fast path must agree with the pure-Python reference codec on every input: where the
reference rejects, the fast path declines (None); where the fast path answers, it answers what
the reference does; encoders produce the same bytes."""

from __future__ import annotations

import dataclasses
import random

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ied._accel import WHY_PYTHON, fast
from ied.ber import DecodeError
from ied.data import BitString, Data, UtcTime
from ied.ethernet import split_ethernet
from ied.goose import pdu as goose

pytestmark = pytest.mark.skipif(fast is None, reason=f"C against Python: {WHY_PYTHON}")

DST = bytes.fromhex("010ccd010001")
SRC = bytes.fromhex("020000000001")

scalars = st.one_of(
    st.booleans().map(lambda v: Data("boolean", v)),
    st.integers(-(2**70), 2**70).map(lambda v: Data("integer", v)),
    st.integers(0, 2**70).map(lambda v: Data("unsigned", v)),
    st.floats(width=32, allow_nan=False).map(lambda v: Data("float32", v)),
    st.floats(allow_nan=False).map(lambda v: Data("float64", v)),
    st.text("01", max_size=70).map(lambda v: Data("bit-string", BitString(v))),
    st.binary(max_size=20).map(lambda v: Data("octet-string", v)),
    st.text(st.characters(max_codepoint=127), max_size=20).map(
        lambda v: Data("visible-string", v)),
    st.builds(UtcTime, st.integers(0, 2**32 - 1), st.integers(0, 2**24 - 1),
              st.integers(0, 255)).map(lambda v: Data("utc-time", v)),
    st.integers(0, 2**20).map(lambda v: Data("bcd", v)),
)
data_values = st.recursive(
    scalars,
    lambda inner: st.lists(inner, max_size=4).map(
        lambda m: Data("structure", tuple(m))) | st.lists(inner, max_size=4).map(
        lambda m: Data("array", tuple(m))),
    max_leaves=12,
)
ascii_text = st.text(st.characters(min_codepoint=32, max_codepoint=126), max_size=70)
pdus = st.builds(
    goose.GoosePdu,
    gocb_ref=ascii_text, time_allowed_to_live=st.integers(0, 2**32),
    dat_set=ascii_text,
    t=st.builds(UtcTime, st.integers(0, 2**32 - 1), st.integers(0, 2**24 - 1),
                st.integers(0, 255)),
    st_num=st.integers(0, 2**32 - 1), sq_num=st.integers(0, 2**32 - 1),
    conf_rev=st.integers(0, 2**32 - 1),
    all_data=st.lists(data_values, max_size=8).map(tuple),
    go_id=st.none() | ascii_text, simulation=st.booleans(), nds_com=st.booleans(),
)


def reference_decode(frame: bytes) -> goose.GooseFrame | DecodeError:
    """The reference decoder with the fast path switched off for the whole call."""
    try:
        dst, src, rest = split_ethernet(frame)
        header = goose.parse_header(dst, src, rest)
        if header.ethertype != goose.GOOSE_ETHERTYPE:
            raise DecodeError("not-goose")
        return goose.GooseFrame(
            header, goose.decode_pdu_reference(rest, header.apdu_start, header.apdu_stop))
    except DecodeError as exc:
        return exc


def check_agreement(frame: bytes) -> None:
    expected = reference_decode(frame)
    answer = fast.decode_frame(frame)
    if isinstance(expected, DecodeError):
        assert answer is None, f"fast path accepted what the reference rejects: {expected}"
    elif answer is not None:
        assert answer == expected
        assert type(answer.pdu) is goose.GoosePdu


@settings(max_examples=300, deadline=None)
@given(pdus, st.sampled_from([None, 0, 10, 4095]))
def test_encoders_agree_and_round_trip(pdu: goose.GoosePdu, vlan: int | None) -> None:
    assert goose.encode_pdu(pdu) == goose.encode_pdu_reference(pdu)
    frame = goose.encode_frame(pdu, DST, SRC, 0x1001, vlan)
    decoded = goose.decode_frame(frame)
    assert decoded.pdu.all_data == pdu.all_data
    check_agreement(frame)


@settings(max_examples=300, deadline=None)
@given(pdus, st.sampled_from([None, 0, 10, 4095]))
def test_encoding_from_fields_is_encoding_the_pdu(pdu: goose.GoosePdu, vlan: int | None) -> None:
    fields = tuple(getattr(pdu, f.name) for f in dataclasses.fields(goose.GoosePdu))
    assert fast.encode_fields(fields, DST, SRC, 0x1001, -1 if vlan is None else vlan, 4,
                              0x8000 if pdu.simulation else 0, 0) == \
        goose.encode_frame(pdu, DST, SRC, 0x1001, vlan)
    assert goose.encode_fields_frame(fields, DST, SRC, 0x1001, vlan) == \
        goose.encode_frame(pdu, DST, SRC, 0x1001, vlan)


@settings(max_examples=2000, deadline=None)
@given(st.floats(0, 2**32 - 1, allow_nan=False) | st.integers(0, 2**32 - 1).map(float)
       | st.floats(allow_nan=False, allow_infinity=False))
def test_utc_time_is_the_reference_conversion(ts: float) -> None:
    expected = UtcTime.from_timestamp(ts)
    answer = fast.utc_from_timestamp(ts)
    assert answer == expected and type(answer) is UtcTime


@settings(max_examples=300, deadline=None)
@given(pdus, st.data())
def test_decoders_agree_on_mutated_frames(pdu: goose.GoosePdu, draw: st.DataObject) -> None:
    frame = bytearray(goose.encode_frame(pdu, DST, SRC, 0x1001, 10))
    for _ in range(draw.draw(st.integers(1, 4))):
        pos = draw.draw(st.integers(12, len(frame) - 1))
        frame[pos] = draw.draw(st.integers(0, 255))
    cut = draw.draw(st.integers(12, len(frame)))
    check_agreement(bytes(frame[:cut]))


def test_decoders_agree_on_random_bytes() -> None:
    rng = random.Random(61850)
    prefix = DST + SRC + b"\x88\xb8\x10\x01"
    for _ in range(5000):
        body = bytes(rng.getrandbits(8) for _ in range(rng.randrange(0, 80)))
        length = (len(body) + 8).to_bytes(2, "big")
        check_agreement(prefix + length + b"\x00\x00\x00\x00\x61" + bytes([len(body)]) + body)
