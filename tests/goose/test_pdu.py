"""GOOSE APDU and frames: golden byte vectors written out by hand from IEC 61850-8-1
(IECGoosePdu, Annex C header) and the MMS Data tags, every strict check with its reason, and
hypothesis round trips. Every test runs through the public codec twice: with the C fast path
(where built) and with the pure-Python reference alone."""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import replace
from types import ModuleType

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ied.ber import DecodeError
from ied.data import BitString, Data, UtcTime
from ied.goose import pdu as goose
from ied.goose.pdu import GoosePdu
from tests.strategies import goose_pdus, macs


@pytest.fixture(params=["fast", "reference"])
def codec(request: pytest.FixtureRequest, monkeypatch: pytest.MonkeyPatch) -> Iterator[ModuleType]:
    if request.param == "reference":
        monkeypatch.setattr(goose, "_fastgoose", None)
    elif goose._fastgoose is None:
        pytest.skip("the C fast path is not built here")
    yield goose


def hexbytes(*parts: str) -> bytes:
    return bytes.fromhex("".join(parts))


# The golden frames below were written from the standard's rules, not produced by our
# encoder. Each was checked once with tshark 4.0.17 (written to a pcap with PcapWriter,
# read back with `tshark -r F -V` and `-T json -x`): tshark decodes every field to the
# values expected here. Its only gaps are its own: it prints a 9-octet floating-point as raw
# octets and an mMSString as ASCII (the raw octets are C3 A9).

# G1: untagged, three Data types, every length short form.
G1 = hexbytes(
    "010ccd010001", "001a2b3c4d5e", "88b8",      # dst (GOOSE multicast), src, EtherType
    "0001", "0057", "0000", "0000",              # APPID 1, Length 87 = 8 + 79, Reserved1/2
    "614d",                                      # goosePdu [APPLICATION 1], 77 octets
    "800e", b"LD/LLN0$GO$gcb".hex(),             # gocbRef [0]
    "810207d0",                                  # timeAllowedtoLive [1] 2000 ms
    "820a", b"LD/LLN0$ds".hex(),                 # datSet [2]
    "8303", b"gcb".hex(),                        # goID [3]
    "8408", "5f5e1000", "800000", "0a",          # t [4]: 1600000000 s, 0.5 s, quality 0x0A
    "850101", "860100", "870100",                # stNum 1, sqNum 0, simulation FALSE
    "880101", "890100", "8a0103",                # confRev 1, ndsCom FALSE, 3 entries
    "ab0a",                                      # allData [11], 10 octets
    "8301ff",                                    # boolean TRUE
    "84020680",                                  # bit-string '10' (Dbpos on), 6 unused bits
    "850180",                                    # integer -128 (one octet)
)
G1_PDU = GoosePdu(
    gocb_ref="LD/LLN0$GO$gcb", time_allowed_to_live=2000, dat_set="LD/LLN0$ds",
    t=UtcTime(1600000000, 0x800000, 0x0A), st_num=1, sq_num=0, conf_rev=1,
    all_data=(Data("boolean", True), Data("bit-string", BitString("10")), Data("integer", -128)),
    go_id="gcb", num_dat_set_entries=3,
)

# G2: 802.1Q tagged, simulation (S-bit and PDU field), ndsCom, no goID, long-form PDU length,
# counters that need a leading zero, and every Data type.
G2 = hexbytes(
    "010ccd010002", "001a2b3c4d5e",
    "8100", "800a",                              # 802.1Q: PCP 4, DEI 0, VID 10
    "88b8", "1001", "00b0",                      # APPID 0x1001, Length 176 = 8 + 168
    "8000", "0000",                              # Reserved1: simulation bit (bit 15) set
    "6181a5",                                    # goosePdu, long form: 165 octets
    "800f", b"SIM/LLN0$GO$all".hex(),
    "810104",                                    # TAL 4 ms
    "820e", b"SIM/LLN0$dsAll".hex(),             # no goID: it is OPTIONAL
    "8408", "5f5e1000", "000000", "00",
    "85020080",                                  # stNum 128: 0x80 needs a leading zero
    "860500ffffffff",                            # sqNum 2^32 - 1
    "8701ff",                                    # simulation TRUE
    "8803010000",                                # confRev 65536
    "8901ff",                                    # ndsCom TRUE
    "8a010d",                                    # 13 entries
    "ab5c",                                      # allData, 92 octets
    "a212",                                      #  1 structure, 18 octets:
    "830100",                                    #    boolean FALSE
    "8403034000",                                #    bit-string '0100000000000' (13 bits)
    "9108", "5f5e1000", "400000", "0a",          #    utc-time, .25 s
    "a10a", "850101", "8501ff", "85020100",      #  2 array of integer 1, -1, 256
    "860200ff",                                  #  3 unsigned 255
    "870508", "3fc00000",                        #  4 floating-point: width 8, 1.5
    "87090b", "c002000000000000",                #  5 floating-point: width 11, -2.25
    "880480ff0259",                              #  6 real: base 2, E = -1, M = 601: 300.5
    "8902dead",                                  #  7 octet-string
    "8a02", b"ok".hex(),                         #  8 visible-string
    "8c060036ee800001",                          #  9 binary-time: 01:00, day 1
    "8d012a",                                    # 10 bcd 42
    "8e0205a0",                                  # 11 booleanArray '101', 5 unused bits
    "8f0328ca22",                                # 12 objId 1.0.9506 (40 + 0; 9506 = 74*128 + 34)
    "9002c3a9",                                  # 13 mMSString 'é' in UTF-8
)
G2_PDU = GoosePdu(
    gocb_ref="SIM/LLN0$GO$all", time_allowed_to_live=4, dat_set="SIM/LLN0$dsAll",
    t=UtcTime(1600000000, 0, 0), st_num=128, sq_num=2**32 - 1, conf_rev=65536,
    all_data=(
        Data("structure", (Data("boolean", False), Data("bit-string", BitString("0100000000000")),
                           Data("utc-time", UtcTime(1600000000, 0x400000, 0x0A)))),
        Data("array", (Data("integer", 1), Data("integer", -1), Data("integer", 256))),
        Data("unsigned", 255),
        Data("float32", 1.5),
        Data("float64", -2.25),
        Data("real", 300.5),
        Data("octet-string", b"\xde\xad"),
        Data("visible-string", "ok"),
        Data("binary-time", bytes.fromhex("0036ee800001")),
        Data("bcd", 42),
        Data("booleanArray", BitString("101")),
        Data("objId", (1, 0, 9506)),
        Data("mMSString", "é"),
    ),
    simulation=True, nds_com=True, num_dat_set_entries=13,
)

# G3: G1's content as a lenient sender might put it: non-minimal long-form lengths, padded
# integers, a sign-extended integer and a 6-octet Ethernet trailer after Length.
G3 = hexbytes(
    "010ccd010001", "001a2b3c4d5e", "88b8",
    "0001", "0062", "0000", "0000",              # Length 98
    "6158",
    "80810e", b"LD/LLN0$GO$gcb".hex(),           # 81 0E: long form where short would do
    "8104000007d0",                              # TAL padded to 4 octets
    "820a", b"LD/LLN0$ds".hex(),
    "8303", b"gcb".hex(),
    "8408", "5f5e1000", "800000", "0a",
    "850400000001", "86020000",                  # stNum, sqNum padded
    "870100", "880101", "890100",
    "8a020003",                                  # numDatSetEntries padded
    "ab82000b",                                  # allData: two-octet long form
    "8301ff", "84020680",
    "8502ff80",                                  # integer -128, sign-extended
    "deadbeef0000",                              # trailer: not part of the APDU
)


@pytest.mark.parametrize(("frame", "expected"), [(G1, G1_PDU), (G2, G2_PDU), (G3, G1_PDU)],
                         ids=["G1", "G2", "G3"])
def test_golden_frames_decode(codec: ModuleType, frame: bytes, expected: GoosePdu) -> None:
    decoded = codec.decode_frame(frame)
    assert decoded.pdu == expected


def test_golden_headers(codec: ModuleType) -> None:
    h1 = codec.decode_frame(G1).header
    assert (h1.dst, h1.src, h1.vlan_id, h1.appid, h1.length) == (
        G1[:6], G1[6:12], None, 1, 87)
    assert (h1.reserved1, h1.reserved2, h1.simulation_bit) == (0, 0, False)
    h2 = codec.decode_frame(G2).header
    assert (h2.vlan_id, h2.vlan_priority, h2.vlan_dei, h2.appid, h2.length) == (10, 4, 0, 0x1001,
                                                                              176)
    assert (h2.reserved1, h2.simulation_bit) == (0x8000, True)
    h3 = codec.decode_frame(G3).header
    assert h3.apdu_stop == len(G3) - 12 - 6  # the trailer is left out


@pytest.mark.parametrize(("frame", "pdu", "vlan"), [(G1, G1_PDU, None), (G2, G2_PDU, 10)],
                         ids=["G1", "G2"])
def test_golden_frames_encode(codec: ModuleType, frame: bytes, pdu: GoosePdu,
                              vlan: int | None) -> None:
    assert codec.encode_frame(pdu, frame[:6], frame[6:12], 0x0001 if vlan is None else 0x1001,
                              vlan_id=vlan) == frame


def test_lenient_frame_re_encodes_minimal(codec: ModuleType) -> None:
    pdu = codec.decode_frame(G3).pdu
    assert codec.encode_frame(pdu, G3[:6], G3[6:12], 1) == G1


def test_num_dat_set_entries_none_means_the_entry_count(codec: ModuleType) -> None:
    pdu = replace(G1_PDU, num_dat_set_entries=None)
    assert codec.encode_frame(pdu, G1[:6], G1[6:12], 1) == G1


def test_simulation_bit_can_differ_from_the_pdu_field(codec: ModuleType) -> None:
    frame = codec.encode_frame(G1_PDU, G1[:6], G1[6:12], 1, simulation_bit=True, reserved2=7)
    decoded = codec.decode_frame(frame)
    assert decoded.header.simulation_bit and not decoded.pdu.simulation
    assert decoded.header.reserved2 == 7


def test_security_field_round_trips(codec: ModuleType) -> None:
    pdu = replace(G1_PDU, security=b"\x01\x02")
    assert codec.decode_frame(codec.encode_frame(pdu, G1[:6], G1[6:12], 1)).pdu == pdu


def test_absent_simulation_and_nds_com_default_to_false(codec: ModuleType) -> None:
    body = G1[22 + 2:].replace(bytes.fromhex("870100"), b"").replace(bytes.fromhex("890100"), b"")
    frame = G1[:16] + (len(body) + 10).to_bytes(2, "big") + G1[18:22] + b"\x61" + bytes(
        (len(body),)) + body
    pdu = codec.decode_frame(frame).pdu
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
def test_strict_checks(codec: ModuleType, frame: bytes, reason: str, offset: int) -> None:
    with pytest.raises(DecodeError) as info:
        codec.decode_frame(frame)
    assert (info.value.reason, info.value.offset) == (reason, offset)


def test_decode_l2_offsets_count_from_rest(codec: ModuleType) -> None:
    frame = _mutate(G1, "8a0103", "8a0102")
    with pytest.raises(DecodeError) as info:
        codec.decode_l2(frame[:6], frame[6:12], frame[12:])
    assert (info.value.reason, info.value.offset) == ("entries-mismatch", 91 - 12)


def _reference_frame(frame: bytes) -> goose.GooseFrame:
    dst, src, rest = goose.split_ethernet(frame)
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
