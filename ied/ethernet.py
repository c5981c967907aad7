"""The Ethernet, 802.1Q and IEC 61850-8-1/9-2 header shared by GOOSE and Sampled Values:
dst, src, [TPID 0x8100, PCP/DEI/VID], EtherType, APPID, Length, Reserved1, Reserved2.
Length counts from APPID to the end of the APDU; bytes after it are an Ethernet trailer."""

from __future__ import annotations

import struct
from collections.abc import Callable
from typing import NamedTuple, TypeVar

from ied.ber import DecodeError

VLAN_TPID = 0x8100
SIMULATION_BIT = 0x8000  # Reserved1 bit 15 (IEC 61850-8-1 Ed.2)
HEADER_LEN = 8           # APPID + Length + Reserved1 + Reserved2
ETHERNET_REST_OFFSET = 12  # where `rest` (the first EtherType field) starts in a frame

T = TypeVar("T")

_PACK_61850 = struct.Struct(">HHHHH")  # EtherType, APPID, Length, Reserved1, Reserved2


class Header(NamedTuple):
    dst: bytes | None          # None where the capture has no destination (Linux SLL)
    src: bytes | None
    vlan_id: int | None        # None: untagged
    vlan_priority: int | None
    vlan_dei: int | None
    ethertype: int
    appid: int
    length: int
    reserved1: int
    reserved2: int
    apdu_start: int            # offset of the APDU in `rest`
    apdu_stop: int             # Length says the APDU ends here

    @property
    def simulation_bit(self) -> bool:
        return bool(self.reserved1 & SIMULATION_BIT)


def mac_text(mac: bytes | None) -> str | None:
    return None if mac is None else mac.hex(":")


def parse_mac(text: str) -> bytes:
    """'01-0C-CD-01-00-01' or '01:0c:cd:01:00:01' -> 6 bytes; ValueError otherwise."""
    raw = bytes.fromhex(text.replace("-", "").replace(":", ""))
    if len(raw) != 6:
        raise ValueError(f"MAC address {text!r} is not 6 octets")
    return raw


def build_header(
    dst: bytes,
    src: bytes,
    ethertype: int,
    appid: int,
    apdu_len: int,
    vlan_id: int | None = None,
    vlan_priority: int = 4,
    reserved1: int = 0,
    reserved2: int = 0,
) -> bytes:
    """Everything in front of the APDU, ready to prepend."""
    tail = _PACK_61850.pack(ethertype, appid, apdu_len + HEADER_LEN, reserved1, reserved2)
    if vlan_id is None:
        return dst + src + tail
    tci = (vlan_priority & 7) << 13 | (vlan_id & 0x0FFF)
    return dst + src + struct.pack(">HH", VLAN_TPID, tci) + tail


def parse_header(dst: bytes | None, src: bytes | None, rest: bytes) -> Header:
    """Parse `rest`, which starts at the first EtherType/TPID field (frame[12:] for Ethernet).

    Checks that Length fits the bytes present; a longer buffer is a trailer and is ignored.
    Error offsets count from the start of `rest`, like those of the APDU decoders.
    """
    vlan_id = vlan_priority = vlan_dei = None
    pos = 0
    if len(rest) >= 4 and rest[0] == 0x81 and rest[1] == 0x00:
        tci = (rest[2] << 8) | rest[3]
        vlan_priority, vlan_dei, vlan_id = tci >> 13, (tci >> 12) & 1, tci & 0x0FFF
        pos = 4
    if len(rest) < pos + 10:
        raise DecodeError("truncated", "frame ends inside the Ethernet/APPID header", pos)
    ethertype, appid, length, reserved1, reserved2 = _PACK_61850.unpack_from(rest, pos)
    apdu_start = pos + 10
    if length < HEADER_LEN:
        raise DecodeError("bad-length", f"Length {length} is shorter than the header", pos + 4)
    apdu_stop = pos + 2 + length
    if apdu_stop > len(rest):
        raise DecodeError(
            "truncated",
            f"Length {length} runs past the frame ({len(rest) - pos - 2} octets follow)",
            pos + 4,
        )
    return Header(dst, src, vlan_id, vlan_priority, vlan_dei, ethertype, appid, length,
                  reserved1, reserved2, apdu_start, apdu_stop)


def frame_ethertype(frame: bytes) -> int:
    """A whole frame's EtherType, behind one 802.1Q tag if it has one."""
    offset = 16 if frame[12:14] == b"\x81\x00" else 12
    return int.from_bytes(frame[offset : offset + 2], "big")


def split_ethernet(frame: bytes) -> tuple[bytes, bytes, bytes]:
    """(dst, src, rest) of an Ethernet frame; rest starts at ETHERNET_REST_OFFSET."""
    if len(frame) < 14:
        raise DecodeError("truncated", "shorter than an Ethernet header", 0)
    return frame[0:6], frame[6:12], frame[ETHERNET_REST_OFFSET:]


def no_fast_path(frame: bytes) -> None:
    """The fast decoder where the C fast path is not built: it declines every frame."""
    return None


def decode_whole_frame(frame: bytes, fast: Callable[[bytes], T | None],
                       decode_l2: Callable[[bytes, bytes, bytes], T]) -> T:
    """A whole Ethernet frame through the fast path, or the reference `decode_l2` where it
    declines; error offsets then count from the frame's first byte."""
    decoded = fast(frame)
    if decoded is not None:
        return decoded
    dst, src, rest = split_ethernet(frame)
    try:
        return decode_l2(dst, src, rest)
    except DecodeError as exc:
        raise exc.shifted(ETHERNET_REST_OFFSET) from None
