"""The shared Ethernet / 802.1Q / APPID header of GOOSE and SV (IEC 61850-8-1 Annex C,
IEEE 802.1Q): build and parse, Length against the bytes present, trailers, the S-bit."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ied.ber import DecodeError
from ied.ethernet import (
    SIMULATION_BIT,
    build_header,
    mac_text,
    parse_header,
    parse_mac,
    split_ethernet,
)

DST = bytes.fromhex("010ccd010001")
SRC = bytes.fromhex("001a2b3c4d5e")


def test_untagged_header_by_hand() -> None:
    raw = build_header(DST, SRC, 0x88B8, 0x0001, apdu_len=79)
    # dst, src, EtherType, APPID 1, Length 87 (= 8 + 79), Reserved1, Reserved2
    assert raw.hex() == "010ccd010001" "001a2b3c4d5e" "88b8" "0001" "0057" "0000" "0000"


def test_tagged_header_by_hand() -> None:
    raw = build_header(DST, SRC, 0x88BA, 0x4000, 94, vlan_id=10, vlan_priority=5,
                       reserved1=SIMULATION_BIT, reserved2=0x1234)
    # TPID 8100, TCI: PCP 5 (101), DEI 0, VID 10 -> 0xA00A
    assert raw.hex() == ("010ccd010001" "001a2b3c4d5e" "8100" "a00a" "88ba"
                         "4000" "0066" "8000" "1234")


@given(st.integers(0, 0xFFFF), st.integers(0, 0xFFFF), st.integers(0, 0xFFFF),
       st.integers(0, 0xFFFF), st.none() | st.integers(0, 0xFFF), st.integers(0, 7),
       st.integers(0, 1400), st.binary(max_size=20))
def test_round_trip(ethertype: int, appid: int, reserved1: int, reserved2: int,
                    vlan_id: int | None, priority: int, apdu_len: int, trailer: bytes) -> None:
    if ethertype == 0x8100:
        ethertype = 0x88B8
    raw = build_header(DST, SRC, ethertype, appid, apdu_len, vlan_id, priority, reserved1,
                       reserved2)
    rest = raw[12:] + bytes(apdu_len) + trailer
    h = parse_header(DST, SRC, rest)
    assert (h.ethertype, h.appid, h.length, h.reserved1, h.reserved2) == (
        ethertype, appid, apdu_len + 8, reserved1, reserved2)
    assert h.vlan_id == vlan_id
    assert h.vlan_priority == (None if vlan_id is None else priority)
    assert h.vlan_dei == (None if vlan_id is None else 0)
    assert h.apdu_stop - h.apdu_start == apdu_len
    assert h.apdu_stop == len(rest) - len(trailer)
    assert h.simulation_bit == bool(reserved1 & 0x8000)


def test_priority_tag_and_dei() -> None:
    h = parse_header(None, SRC, bytes.fromhex("8100" "9000" "88b8" "0001" "0008" "0000" "0000"))
    assert (h.vlan_priority, h.vlan_dei, h.vlan_id) == (4, 1, 0)  # VID 0: priority tagged
    assert h.dst is None  # a cooked capture has no destination


@pytest.mark.parametrize(("rest_hex", "reason", "offset"), [
    ("88b8" "0001" "0008" "0000", "truncated", 0),           # ends inside the header
    ("8100" "8000" "88b8" "0001" "0008", "truncated", 4),
    ("88b8" "0001" "0007" "0000" "0000", "bad-length", 4),   # Length < 8
    ("88b8" "0001" "0009" "0000" "0000", "truncated", 4),    # Length runs past the frame
])
def test_bad_headers(rest_hex: str, reason: str, offset: int) -> None:
    with pytest.raises(DecodeError) as info:
        parse_header(DST, SRC, bytes.fromhex(rest_hex))
    assert (info.value.reason, info.value.offset) == (reason, offset)


def test_split_ethernet() -> None:
    frame = DST + SRC + b"\x88\xb8"
    assert split_ethernet(frame) == (DST, SRC, b"\x88\xb8")
    with pytest.raises(DecodeError) as info:
        split_ethernet(frame[:13])
    assert info.value.reason == "truncated"


@pytest.mark.parametrize("text", ["01-0C-CD-01-00-01", "01:0c:cd:01:00:01", "010CCD010001"])
def test_parse_mac(text: str) -> None:
    assert parse_mac(text) == DST
    assert mac_text(parse_mac(text)) == "01:0c:cd:01:00:01"  # tshark's spelling
    assert mac_text(None) is None


@pytest.mark.parametrize("text", ["01-0C-CD-01-00", "01-0C-CD-01-00-01-02", "zz-0C-CD-01-00-01"])
def test_parse_mac_rejects(text: str) -> None:
    with pytest.raises(ValueError):
        parse_mac(text)
