"""The GOOSE APDU (IEC 61850-8-1 IECGoosePdu, [APPLICATION 1]) and whole GOOSE frames.

Fields are IMPLICIT context tags 0x80..0x8C in a fixed order. Encoding always writes
simulation and ndsCom (as libiec61850 and vendor IEDs do); decoding accepts them absent
(DEFAULT FALSE), checks order, presence, the 8-octet `t` and numDatSetEntries.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import NamedTuple

from ied._accel import fast
from ied.ber import DecodeError, decode_unsigned, encode_length, encode_unsigned, read_header
from ied.data import Data, UtcTime, decode_data_sequence, encode_data
from ied.ethernet import (
    HEADER_LEN,
    SIMULATION_BIT,
    Header,
    build_header,
    decode_whole_frame,
    no_fast_path,
    parse_header,
)
from ied.goose.stream import GOOSE_ETHERTYPE

TAG_GOOSE_PDU = 0x61

_FIELD_NAMES = {
    0x80: "gocbRef", 0x81: "timeAllowedtoLive", 0x82: "datSet", 0x83: "goID", 0x84: "t",
    0x85: "stNum", 0x86: "sqNum", 0x87: "simulation", 0x88: "confRev", 0x89: "ndsCom",
    0x8A: "numDatSetEntries", 0xAB: "allData", 0x8C: "security",
}
_ORDER = {tag: i for i, tag in enumerate(_FIELD_NAMES)}
_REQUIRED = (0x80, 0x81, 0x82, 0x84, 0x85, 0x86, 0x88, 0x8A, 0xAB)


@dataclass(frozen=True, slots=True)
class GoosePdu:
    gocb_ref: str
    time_allowed_to_live: int          # ms
    dat_set: str
    t: UtcTime                         # time of the last state change
    st_num: int
    sq_num: int
    conf_rev: int
    all_data: tuple[Data, ...]
    go_id: str | None = None
    simulation: bool = False
    nds_com: bool = False
    num_dat_set_entries: int | None = None   # None: len(all_data) when encoding
    security: bytes | None = None

    def with_state(self, st_num: int, sq_num: int) -> GoosePdu:
        return replace(self, st_num=st_num, sq_num=sq_num)


class GooseFrame(NamedTuple):
    header: Header
    pdu: GoosePdu


def _text(tag: int, value: str) -> bytes:
    raw = value.encode("ascii")
    return bytes((tag,)) + encode_length(len(raw)) + raw


def _uint(tag: int, value: int) -> bytes:
    raw = encode_unsigned(value)
    return bytes((tag, len(raw))) + raw


def encode_pdu(pdu: GoosePdu) -> bytes:
    if fast is not None:
        apdu = fast.encode_apdu(pdu)
        if apdu is not None:
            return apdu
    return encode_pdu_reference(pdu)


def encode_pdu_reference(pdu: GoosePdu) -> bytes:
    """The pure-Python encoder: what the fast path must reproduce byte for byte."""
    data = b"".join([encode_data(item) for item in pdu.all_data])
    entries = len(pdu.all_data) if pdu.num_dat_set_entries is None else pdu.num_dat_set_entries
    parts = [
        _text(0x80, pdu.gocb_ref),
        _uint(0x81, pdu.time_allowed_to_live),
        _text(0x82, pdu.dat_set),
    ]
    if pdu.go_id is not None:
        parts.append(_text(0x83, pdu.go_id))
    parts += [
        b"\x84\x08" + pdu.t.to_bytes(),
        _uint(0x85, pdu.st_num),
        _uint(0x86, pdu.sq_num),
        b"\x87\x01\xff" if pdu.simulation else b"\x87\x01\x00",
        _uint(0x88, pdu.conf_rev),
        b"\x89\x01\xff" if pdu.nds_com else b"\x89\x01\x00",
        _uint(0x8A, entries),
        b"\xab" + encode_length(len(data)) + data,
    ]
    if pdu.security is not None:
        parts.append(b"\x8c" + encode_length(len(pdu.security)) + pdu.security)
    body = b"".join(parts)
    return b"\x61" + encode_length(len(body)) + body


def encode_frame(
    pdu: GoosePdu,
    dst: bytes,
    src: bytes,
    appid: int,
    vlan_id: int | None = None,
    vlan_priority: int = 4,
    simulation_bit: bool | None = None,
    reserved2: int = 0,
) -> bytes:
    """A whole Ethernet frame. The S-bit follows `pdu.simulation` unless given."""
    sim = pdu.simulation if simulation_bit is None else simulation_bit
    if fast is not None:
        frame = fast.encode_frame(pdu, dst, src, appid, -1 if vlan_id is None else vlan_id,
                                  vlan_priority, SIMULATION_BIT if sim else 0, reserved2)
        if frame is not None:
            return frame
    apdu = encode_pdu(pdu)
    header = build_header(dst, src, GOOSE_ETHERTYPE, appid, len(apdu), vlan_id, vlan_priority,
                          SIMULATION_BIT if sim else 0, reserved2)
    return header + apdu


def encode_fields_frame(fields: tuple[object, ...], dst: bytes, src: bytes, appid: int,
                        vlan_id: int | None = None, vlan_priority: int = 4) -> bytes:
    """encode_frame(GoosePdu(*fields), ...) without making the GoosePdu where the C fast path
    is there: a publisher encodes a state per frame and needs the dataclass only when asked.
    `fields` are GoosePdu's 13 values in its field order."""
    sim = bool(fields[9])
    if fast is not None:
        frame = fast.encode_fields(fields, dst, src, appid, -1 if vlan_id is None else vlan_id,
                                   vlan_priority, SIMULATION_BIT if sim else 0, 0)
        if frame is not None:
            return frame
    return encode_frame(GoosePdu(*fields), dst, src, appid, vlan_id, vlan_priority)  # type: ignore[arg-type]


# UtcTime.from_timestamp, in C where it runs (the publisher stamps every state change).
utc_time: Callable[[float], UtcTime] = (
    UtcTime.from_timestamp if fast is None else fast.utc_from_timestamp)


def _visible(buf: bytes, start: int, stop: int, tag: int) -> str:
    try:
        return bytes(buf[start:stop]).decode("ascii")
    except UnicodeDecodeError:
        raise DecodeError("bad-string", f"{_FIELD_NAMES[tag]} is not ASCII", start) from None


def decode_pdu(buf: bytes, pos: int, stop: int) -> GoosePdu:
    """Decode the APDU that must fill buf[pos:stop] exactly."""
    if fast is not None:
        pdu = fast.decode_apdu(buf, pos, stop)
        if pdu is not None:
            return pdu
    return decode_pdu_reference(buf, pos, stop)


def decode_pdu_reference(buf: bytes, pos: int, stop: int) -> GoosePdu:
    """The pure-Python decoder: the reference, and the one that names every rejection."""
    try:
        tag, start, end = read_header(buf, pos, stop)
    except DecodeError as exc:
        if exc.reason != "length-overrun":
            raise
        raise DecodeError("length-mismatch", f"goosePdu runs past Length ({exc.detail})",
                          pos) from None
    if tag != TAG_GOOSE_PDU:
        raise DecodeError("unknown-tag", f"APDU tag 0x{tag:02X} is not goosePdu (0x61)", pos)
    if end != stop:
        raise DecodeError(
            "length-mismatch",
            f"goosePdu length {end - start} disagrees with Length ({stop - start} octets)",
            pos,
        )
    fields: dict[int, tuple[int, int]] = {}
    last = -1
    pos = start
    while pos < end:
        tag, fstart, fstop = read_header(buf, pos, end)
        order = _ORDER.get(tag)
        if order is None:
            raise DecodeError("unknown-tag", f"unknown goosePdu field tag 0x{tag:02X}", pos)
        if order <= last:
            raise DecodeError("misplaced-tag", f"{_FIELD_NAMES[tag]} out of order", pos)
        last = order
        fields[tag] = (fstart, fstop)
        pos = fstop
    for tag in _REQUIRED:
        if tag not in fields:
            raise DecodeError("missing-field", f"{_FIELD_NAMES[tag]} is missing", start)

    def uint(tag: int) -> int:
        return decode_unsigned(buf, *fields[tag])

    def flag(tag: int) -> bool:
        if tag not in fields:
            return False
        fstart, fstop = fields[tag]
        if fstop - fstart != 1:
            raise DecodeError("bad-boolean", f"{_FIELD_NAMES[tag]} is not one octet", fstart)
        return buf[fstart] != 0

    t_start, t_stop = fields[0x84]
    if t_stop - t_start != 8:
        raise DecodeError("bad-utc-time", f"t is {t_stop - t_start} octets, not 8", t_start)
    data_start, data_stop = fields[0xAB]
    all_data = decode_data_sequence(buf, data_start, data_stop)
    entries = uint(0x8A)
    if entries != len(all_data):
        raise DecodeError(
            "entries-mismatch",
            f"numDatSetEntries {entries} but allData holds {len(all_data)}",
            data_start,
        )
    go_id = _visible(buf, *fields[0x83], 0x83) if 0x83 in fields else None
    security = bytes(buf[slice(*fields[0x8C])]) if 0x8C in fields else None
    return GoosePdu(
        gocb_ref=_visible(buf, *fields[0x80], 0x80),
        time_allowed_to_live=uint(0x81),
        dat_set=_visible(buf, *fields[0x82], 0x82),
        t=UtcTime.from_bytes(bytes(buf[t_start:t_stop])),
        st_num=uint(0x85),
        sq_num=uint(0x86),
        conf_rev=uint(0x88),
        all_data=all_data,
        go_id=go_id,
        simulation=flag(0x87),
        nds_com=flag(0x89),
        num_dat_set_entries=entries,
        security=security,
    )


def decode_l2(dst: bytes | None, src: bytes | None, rest: bytes) -> GooseFrame:
    """Decode from the first EtherType field on (for captures without a full MAC header)."""
    header = parse_header(dst, src, rest)
    if header.ethertype != GOOSE_ETHERTYPE:
        raise DecodeError("not-goose", f"EtherType 0x{header.ethertype:04X}",
                          header.apdu_start - HEADER_LEN - 2)
    return GooseFrame(header, decode_pdu(rest, header.apdu_start, header.apdu_stop))


# The C decoder alone: None when C does not run or declines the frame (then only the
# reference can say what is wrong with it). The C function itself where C runs: a Python
# wrapper would cost a frame on every frame received.
decode_frame_fast: Callable[[bytes], GooseFrame | None] = (
    no_fast_path if fast is None else fast.decode_frame)


def decode_frame(frame: bytes) -> GooseFrame:
    """Decode a whole Ethernet frame; error offsets count from the frame's first byte."""
    return decode_whole_frame(frame, decode_frame_fast, decode_l2)
