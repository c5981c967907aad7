"""Sampled Values (IEC 61850-9-2) savPdu and whole SV frames.

savPdu [APPLICATION 0] { noASDU [0] (1..65535), security [1] OPTIONAL, seqASDU [2] SEQUENCE
OF ASDU }. ASDU { svID [0], datSet [1] OPT, smpCnt [2] INT16U, confRev [3] INT32U, refrTm [4]
OPT, smpSynch [5] INT8U, smpRate [6] OPT, sample [7], smpMod [8] OPT, gmIdentity [9] OPT
(IEC 61869-9) }. smpCnt, confRev, smpSynch, smpRate, smpMod and gmIdentity are OCTET STRINGs
of fixed size (2, 4, 1, 2, 2, 8), not BER INTEGERs, so other sizes are rejected. The sample is
9-2LE style: a sequence of (INT32 value, 32-bit quality) pairs.
"""

from __future__ import annotations

import struct
from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

from ied._accel import fast
from ied.ber import DecodeError, decode_unsigned, encode_length, encode_unsigned, read_header
from ied.data import UtcTime
from ied.ethernet import (
    HEADER_LEN,
    SIMULATION_BIT,
    Header,
    build_header,
    decode_whole_frame,
    no_fast_path,
    parse_header,
)
from ied.sv.stream import SV_ETHERTYPE

TAG_SAV_PDU = 0x60

_ASDU_FIELDS = {
    0x80: "svID", 0x81: "datSet", 0x82: "smpCnt", 0x83: "confRev", 0x84: "refrTm",
    0x85: "smpSynch", 0x86: "smpRate", 0x87: "sample", 0x88: "smpMod", 0x89: "gmIdentity",
}
_ASDU_ORDER = {tag: i for i, tag in enumerate(_ASDU_FIELDS)}
_ASDU_REQUIRED = (0x80, 0x82, 0x83, 0x85, 0x87)
_FIXED_SIZE = {0x82: 2, 0x83: 4, 0x84: 8, 0x85: 1, 0x86: 2, 0x88: 2, 0x89: 8}
_SECURITY_TAGS = (0x81, 0xA1)  # [1] ANY: explicit (constructed) by the ASN.1; some send 0x81
_SAMPLE = struct.Struct(">iI")


@dataclass(frozen=True, slots=True)
class SvAsdu:
    sv_id: str
    smp_cnt: int
    conf_rev: int
    smp_synch: int
    samples: tuple[tuple[int, int], ...]   # (value, quality) pairs
    dat_set: str | None = None
    refr_tm: UtcTime | None = None
    smp_rate: int | None = None
    smp_mod: int | None = None
    gm_identity: bytes | None = None      # 8 octets, IEC 61869-9


class SvFrame(NamedTuple):
    header: Header
    asdus: tuple[SvAsdu, ...]
    security: bytes | None


def _field(tag: int, content: bytes) -> bytes:
    return bytes((tag,)) + encode_length(len(content)) + content


def encode_asdu(asdu: SvAsdu) -> bytes:
    sample = b"".join([_SAMPLE.pack(v, q) for v, q in asdu.samples])
    parts = [_field(0x80, asdu.sv_id.encode("ascii"))]
    if asdu.dat_set is not None:
        parts.append(_field(0x81, asdu.dat_set.encode("ascii")))
    parts += [
        b"\x82\x02" + struct.pack(">H", asdu.smp_cnt),
        b"\x83\x04" + struct.pack(">I", asdu.conf_rev),
    ]
    if asdu.refr_tm is not None:
        parts.append(b"\x84\x08" + asdu.refr_tm.to_bytes())
    parts.append(b"\x85\x01" + bytes((asdu.smp_synch,)))
    if asdu.smp_rate is not None:
        parts.append(b"\x86\x02" + struct.pack(">H", asdu.smp_rate))
    parts.append(_field(0x87, sample))
    if asdu.smp_mod is not None:
        parts.append(b"\x88\x02" + struct.pack(">H", asdu.smp_mod))
    if asdu.gm_identity is not None:
        if len(asdu.gm_identity) != 8:
            raise ValueError("gmIdentity must be 8 octets")
        parts.append(b"\x89\x08" + asdu.gm_identity)
    body = b"".join(parts)
    return b"\x30" + encode_length(len(body)) + body


def encode_pdu(asdus: tuple[SvAsdu, ...], security: bytes | None = None) -> bytes:
    if not 1 <= len(asdus) <= 0xFFFF:
        raise ValueError(f"noASDU must be 1..65535, not {len(asdus)}")
    seq = b"".join([encode_asdu(a) for a in asdus])
    parts = [_field(0x80, encode_unsigned(len(asdus)))]
    if security is not None:
        parts.append(_field(0x81, security))
    parts.append(_field(0xA2, seq))
    body = b"".join(parts)
    return b"\x60" + encode_length(len(body)) + body


def encode_frame(
    asdus: tuple[SvAsdu, ...],
    dst: bytes,
    src: bytes,
    appid: int,
    vlan_id: int | None = None,
    vlan_priority: int = 4,
    simulation_bit: bool = False,
) -> bytes:
    apdu = encode_pdu(asdus)
    header = build_header(dst, src, SV_ETHERTYPE, appid, len(apdu), vlan_id, vlan_priority,
                          SIMULATION_BIT if simulation_bit else 0)
    return header + apdu


def _decode_asdu(buf: bytes, first: int, stop: int) -> SvAsdu:
    fields: dict[int, tuple[int, int]] = {}
    last = -1
    pos = first
    while pos < stop:
        tag, start, end = read_header(buf, pos, stop)
        order = _ASDU_ORDER.get(tag)
        if order is None:
            raise DecodeError("unknown-tag", f"unknown ASDU field tag 0x{tag:02X}", pos)
        if order <= last:
            raise DecodeError("misplaced-tag", f"{_ASDU_FIELDS[tag]} out of order", pos)
        size = _FIXED_SIZE.get(tag)
        if size is not None and end - start != size:
            raise DecodeError("bad-field-size",
                              f"{_ASDU_FIELDS[tag]} is {end - start} octets, not {size}", pos)
        last = order
        fields[tag] = (start, end)
        pos = end
    for tag in _ASDU_REQUIRED:
        if tag not in fields:
            raise DecodeError("missing-field", f"ASDU {_ASDU_FIELDS[tag]} is missing", first)
    s_start, s_stop = fields[0x87]
    if (s_stop - s_start) % 8:
        raise DecodeError("bad-sample", "sample is not a whole number of value+quality", s_start)
    return SvAsdu(
        sv_id=_text(buf, fields[0x80], "svID"),
        smp_cnt=_octets_uint(buf, fields[0x82]),
        conf_rev=_octets_uint(buf, fields[0x83]),
        smp_synch=buf[fields[0x85][0]],
        samples=tuple(_SAMPLE.iter_unpack(buf[s_start:s_stop])),
        dat_set=_text(buf, fields[0x81], "datSet") if 0x81 in fields else None,
        refr_tm=UtcTime.from_bytes(bytes(buf[slice(*fields[0x84])])) if 0x84 in fields else None,
        smp_rate=_octets_uint(buf, fields[0x86]) if 0x86 in fields else None,
        smp_mod=_octets_uint(buf, fields[0x88]) if 0x88 in fields else None,
        gm_identity=bytes(buf[slice(*fields[0x89])]) if 0x89 in fields else None,
    )


def _text(buf: bytes, span: tuple[int, int], name: str) -> str:
    start, end = span
    try:
        return bytes(buf[start:end]).decode("ascii")
    except UnicodeDecodeError:
        raise DecodeError("bad-string", f"{name} is not ASCII", start) from None


def _octets_uint(buf: bytes, span: tuple[int, int]) -> int:
    """A fixed-size unsigned field (its size was checked): the octets are the value."""
    return int.from_bytes(buf[span[0] : span[1]], "big")


def decode_pdu(buf: bytes, pos: int, stop: int) -> tuple[tuple[SvAsdu, ...], bytes | None]:
    """Decode the savPdu that must fill buf[pos:stop] exactly; returns (ASDUs, security)."""
    if fast is not None:
        asdus = fast.decode_sv_apdu(buf, pos, stop)
        if asdus is not None:
            return asdus, None
    return decode_pdu_reference(buf, pos, stop)


def decode_pdu_reference(buf: bytes, pos: int, stop: int
                         ) -> tuple[tuple[SvAsdu, ...], bytes | None]:
    """The pure-Python decoder: the reference, and the one that names every rejection."""
    try:
        tag, start, end = read_header(buf, pos, stop)
    except DecodeError as exc:
        if exc.reason != "length-overrun":
            raise
        raise DecodeError("length-mismatch", "savPdu runs past Length", pos) from None
    if tag != TAG_SAV_PDU:
        raise DecodeError("unknown-tag", f"APDU tag 0x{tag:02X} is not savPdu (0x60)", pos)
    if end != stop:
        raise DecodeError("length-mismatch", "savPdu length disagrees with Length", pos)
    if start == end:
        raise DecodeError("missing-field", "noASDU is missing", start)
    tag, n_start, n_stop = read_header(buf, start, end)
    if tag != 0x80:
        raise DecodeError("missing-field", "noASDU is missing", start)
    no_asdu = decode_unsigned(buf, n_start, n_stop)
    if no_asdu == 0:
        raise DecodeError("bad-no-asdu", "noASDU is 0 (must be 1..65535)", start)
    pos = n_stop
    if pos == end:
        raise DecodeError("missing-field", "seqASDU is missing", pos)
    security = None
    tag, s_start, s_stop = read_header(buf, pos, end)
    if tag in _SECURITY_TAGS:
        security = bytes(buf[s_start:s_stop])
        pos = s_stop
        if pos == end:
            raise DecodeError("missing-field", "seqASDU is missing", pos)
        tag, s_start, s_stop = read_header(buf, pos, end)
    if tag != 0xA2:
        raise DecodeError("missing-field", f"seqASDU is missing (tag 0x{tag:02X})", pos)
    if s_stop != end:
        raise DecodeError("unknown-tag", "octets after seqASDU", s_stop)
    asdus = []
    pos = s_start
    while pos < s_stop:
        tag, a_start, a_stop = read_header(buf, pos, s_stop)
        if tag != 0x30:
            raise DecodeError("unknown-tag", f"ASDU tag 0x{tag:02X} is not SEQUENCE", pos)
        asdus.append(_decode_asdu(buf, a_start, a_stop))
        pos = a_stop
    if len(asdus) != no_asdu:
        raise DecodeError("entries-mismatch", f"noASDU {no_asdu} but {len(asdus)} ASDUs", start)
    return tuple(asdus), security


def decode_l2(dst: bytes | None, src: bytes | None, rest: bytes) -> SvFrame:
    header = parse_header(dst, src, rest)
    if header.ethertype != SV_ETHERTYPE:
        raise DecodeError("not-sv", f"EtherType 0x{header.ethertype:04X}",
                          header.apdu_start - HEADER_LEN - 2)
    asdus, security = decode_pdu(rest, header.apdu_start, header.apdu_stop)
    return SvFrame(header, asdus, security)


# The C decoder alone: None when C does not run or declines the frame (then only the
# reference can say what is wrong with it). The C function itself where C runs: a Python
# wrapper would cost a frame on every frame received.
decode_frame_fast: Callable[[bytes], SvFrame | None] = (
    no_fast_path if fast is None else fast.decode_sv_frame)


def decode_frame(frame: bytes) -> SvFrame:
    """Decode a whole Ethernet frame; error offsets count from the frame's first byte."""
    return decode_whole_frame(frame, decode_frame_fast, decode_l2)
