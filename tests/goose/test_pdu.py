"""GOOSE APDU and frames: golden byte vectors written out by hand from IEC 61850-8-1
(IECGoosePdu, Annex C header) and the MMS Data tags, every strict check with its reason, and
hypothesis round trips, through the public codec: with C in the suite's first pass and with
the Python reference alone in its IED_PURE_PYTHON=1 pass (scripts/test.sh)."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ied.ber import DecodeError
from ied.data import Data
from ied.ethernet import split_ethernet
from ied.goose import pdu as goose
from ied.goose.pdu import GoosePdu
from tests.golden import G1, G1_PDU, G2, G2_PDU, G3
from tests.strategies import goose_pdus, macs


@pytest.mark.parametrize(("frame", "expected"), [(G1, G1_PDU), (G2, G2_PDU), (G3, G1_PDU)],
                         ids=["G1", "G2", "G3"])
def test_golden_frames_decode(frame: bytes, expected: GoosePdu) -> None:
    decoded = goose.decode_frame(frame)
    assert decoded.pdu == expected


def test_golden_headers() -> None:
    h1 = goose.decode_frame(G1).header
    assert (h1.dst, h1.src, h1.vlan_id, h1.appid, h1.length) == (
        G1[:6], G1[6:12], None, 1, 87)
    assert (h1.reserved1, h1.reserved2, h1.simulation_bit) == (0, 0, False)
    h2 = goose.decode_frame(G2).header
    assert (h2.vlan_id, h2.vlan_priority, h2.vlan_dei, h2.appid, h2.length) == (10, 4, 0, 0x1001,
                                                                              176)
    assert (h2.reserved1, h2.simulation_bit) == (0x8000, True)
    h3 = goose.decode_frame(G3).header
    assert h3.apdu_stop == len(G3) - 12 - 6  # the trailer is left out


@pytest.mark.parametrize(("frame", "pdu", "vlan"), [(G1, G1_PDU, None), (G2, G2_PDU, 10)],
                         ids=["G1", "G2"])
def test_golden_frames_encode(frame: bytes, pdu: GoosePdu,
                              vlan: int | None) -> None:
    assert goose.encode_frame(pdu, frame[:6], frame[6:12], 0x0001 if vlan is None else 0x1001,
                              vlan_id=vlan) == frame


def test_lenient_frame_re_encodes_minimal() -> None:
    pdu = goose.decode_frame(G3).pdu
    assert goose.encode_frame(pdu, G3[:6], G3[6:12], 1) == G1


def test_num_dat_set_entries_none_means_the_entry_count() -> None:
    pdu = replace(G1_PDU, num_dat_set_entries=None)
    assert goose.encode_frame(pdu, G1[:6], G1[6:12], 1) == G1


def test_simulation_bit_can_differ_from_the_pdu_field() -> None:
    frame = goose.encode_frame(G1_PDU, G1[:6], G1[6:12], 1, simulation_bit=True, reserved2=7)
    decoded = goose.decode_frame(frame)
    assert decoded.header.simulation_bit and not decoded.pdu.simulation
    assert decoded.header.reserved2 == 7


def test_security_field_round_trips() -> None:
    pdu = replace(G1_PDU, security=b"\x01\x02")
    assert goose.decode_frame(goose.encode_frame(pdu, G1[:6], G1[6:12], 1)).pdu == pdu


def test_absent_simulation_and_nds_com_default_to_false() -> None:
    body = G1[22 + 2:].replace(bytes.fromhex("870100"), b"").replace(bytes.fromhex("890100"), b"")
    frame = G1[:16] + (len(body) + 10).to_bytes(2, "big") + G1[18:22] + b"\x61" + bytes(
        (len(body),)) + body
    pdu = goose.decode_frame(frame).pdu
    assert pdu == G1_PDU


def _mutate(frame: bytes, old: str, new: str) -> bytes:
    """Replace octets inside G1's PDU and fix the goosePdu length and Length to match."""
    body = frame[24:]
    assert bytes.fromhex(old) in body
    body = body.replace(bytes.fromhex(old), bytes.fromhex(new), 1)
    return (frame[:16] + (len(body) + 10).to_bytes(2, "big") + frame[18:22]
            + b"\x61" + bytes((len(body),)) + body)


# Each strict check, with the reason and the frame offset it names. G1's layout: goosePdu at
# 22, gocbRef 24, TAL 40, datSet 44, goID 56, t 61, stNum 71, sqNum 74, simulation 77,
# confRev 80, ndsCom 83, numDatSetEntries 86, allData 89 (members at 91, 94, 98).
BAD = [
    ("truncated frame", G1[:60], "truncated", 16),
    ("no room for the header", G1[:20], "truncated", 12),
    ("Length longer than the bytes", G1[:16] + b"\x00\x58" + G1[18:], "truncated", 16),
    ("Length shorter than the goosePdu", G1[:16] + b"\x00\x56" + G1[18:], "length-mismatch",
     22),
    ("goosePdu shorter than Length", G1[:23] + b"\x4c" + G1[24:], "length-mismatch", 22),
    ("Length below 8", G1[:16] + b"\x00\x07" + G1[18:], "bad-length", 16),
    ("not a goosePdu", G1[:22] + b"\x60" + G1[23:], "unknown-tag", 22),
    ("not GOOSE", G1[:12] + b"\x88\xba" + G1[14:], "not-goose", 12),
    ("entries disagree", _mutate(G1, "8a0103", "8a0102"), "entries-mismatch", 91),
    ("unknown field tag", _mutate(G1, "870100", "8d0100"), "unknown-tag", 77),
    ("field out of order", _mutate(G1, "850101860100", "860100850101"), "misplaced-tag", 74),
    ("duplicate field", _mutate(G1, "860100", "860100860100"), "misplaced-tag", 77),
    ("t of 7 octets", _mutate(G1, "84085f5e10008000000a", "84075f5e100080000a"),
     "bad-utc-time", 63),
    ("zero-length stNum", _mutate(G1, "850101", "8500"), "zero-length-integer", 73),
    ("zero-length integer in allData",
     _mutate(G1, "ab0a8301ff84020680850180", "ab098301ff840206808500"), "zero-length-integer",
     100),
    ("bit-string pad bits set", _mutate(G1, "84020680", "84020681"), "bad-bit-string-padding",
     96),
    ("bit-string padding 8", _mutate(G1, "84020680", "84020880"), "bad-bit-string-padding", 96),
    ("missing confRev", _mutate(G1, "880101", ""), "missing-field", 24),
    ("simulation of 2 octets", _mutate(G1, "870100", "87020000"), "bad-boolean", 79),
    ("gocbRef not ASCII", _mutate(G1, "4c442f", "4cc42f"), "bad-string", 26),
    ("negative sqNum", _mutate(G1, "860100", "8601ff"), "negative-unsigned", 76),
    ("member runs past allData", _mutate(G1, "850180", "850280"), "length-overrun", 100),
]


@pytest.mark.parametrize(("frame", "reason", "offset"), [b[1:] for b in BAD],
                         ids=[b[0] for b in BAD])
def test_strict_checks(frame: bytes, reason: str, offset: int) -> None:
    with pytest.raises(DecodeError) as info:
        goose.decode_frame(frame)
    assert (info.value.reason, info.value.offset) == (reason, offset)


def test_decode_l2_offsets_count_from_rest() -> None:
    frame = _mutate(G1, "8a0103", "8a0102")
    with pytest.raises(DecodeError) as info:
        goose.decode_l2(frame[:6], frame[6:12], frame[12:])
    assert (info.value.reason, info.value.offset) == ("entries-mismatch", 91 - 12)


def _reference_frame(frame: bytes) -> goose.GooseFrame:
    dst, src, rest = split_ethernet(frame)
    header = goose.parse_header(dst, src, rest)
    return goose.GooseFrame(header, goose.decode_pdu_reference(rest, header.apdu_start,
                                                               header.apdu_stop))


@given(goose_pdus, macs, macs, st.integers(0, 0xFFFF), st.none() | st.integers(0, 0xFFF),
       st.integers(0, 7), st.booleans(), st.integers(0, 0xFFFF))
def test_frame_round_trip(pdu: GoosePdu, dst: bytes, src: bytes, appid: int,
                          vlan: int | None, priority: int, sbit: bool, reserved2: int) -> None:
    frame = goose.encode_frame(pdu, dst, src, appid, vlan, priority, sbit, reserved2)
    expected = replace(pdu, num_dat_set_entries=len(pdu.all_data))
    for decoded in (goose.decode_frame(frame), _reference_frame(frame)):
        assert decoded.pdu == expected
        h = decoded.header
        assert (h.dst, h.src, h.appid, h.vlan_id, h.simulation_bit, h.reserved2) == (
            dst, src, appid, vlan, sbit, reserved2)
        assert h.length == len(frame) - (16 if vlan is None else 20) + 2
    assert goose.encode_pdu(pdu) == goose.encode_pdu_reference(pdu)


@given(goose_pdus)
def test_pdu_encoding_is_canonical(pdu: GoosePdu) -> None:
    """Re-encoding what was decoded gives the same octets (minimal BER both times)."""
    apdu = goose.encode_pdu(pdu)
    assert goose.encode_pdu(goose.decode_pdu(apdu, 0, len(apdu))) == apdu


def test_float_nan_survives() -> None:
    pdu = replace(G1_PDU, all_data=(Data("float32", math.nan),), num_dat_set_entries=None)
    (item,) = goose.decode_frame(goose.encode_frame(pdu, G1[:6], G1[6:12], 1)).pdu.all_data
    assert item.type == "float32" and math.isnan(item.value)  # type: ignore[arg-type]


def test_with_state() -> None:
    assert G1_PDU.with_state(9, 4) == replace(G1_PDU, st_num=9, sq_num=4)
