"""Reading and writing packet captures, so frames can come from Wireshark/tcpdump files and
our own traffic can be inspected by them.

The reader takes classic pcap (either byte order, micro- or nanosecond, and the "modified"
pcap of Alexey Kuznetzov's patched libpcap, magic a1b2cd34, whose records carry 8 more
bytes: interface index, protocol, packet type) and pcapng (either
byte order per section, per-interface timestamp resolution and offset; EPB, SPB and the
obsolete PB), with Ethernet, Linux cooked SLL and SLL2 link types. Anything truncated or
garbled raises PcapError with a reason, never another exception, because captures are input
from users. The writer produces classic pcap with Ethernet link type.
"""

from __future__ import annotations

import math
import os
import struct
import time
from collections.abc import Iterator
from dataclasses import dataclass
from types import TracebackType
from typing import BinaryIO, Self, TypeAlias

from ied.errors import UsageError

LINKTYPE_ETHERNET = 1
LINKTYPE_LINUX_SLL = 113
LINKTYPE_LINUX_SLL2 = 276

MAX_PACKET = 262144  # the largest record Wireshark accepts for Ethernet; beyond is garbage
_MAX_BLOCK = 16 * 1024 * 1024 + MAX_PACKET

_PCAP_MAGIC_US = 0xA1B2C3D4
_PCAP_MAGIC_NS = 0xA1B23C4D
_PCAP_MAGIC_MODIFIED = 0xA1B2CD34  # microseconds; records: ifindex u32, protocol u16, type, pad
_MODIFIED_EXTRA = 8
_PCAPNG_SHB = 0x0A0D0D0A
_PCAPNG_BOM = 0x1A2B3C4D
_IDB, _PB, _SPB, _EPB = 1, 2, 3, 6
# Blocks Wireshark shows as frames of their own although they hold no packet: systemd journal
# export and custom blocks. They are not yielded but counted, so indexes match Wireshark's.
_COUNTED_NON_PACKETS = frozenset({0x00000009, 0x00000BAD, 0x40000BAD})
_OPT_END, _OPT_IF_TSRESOL, _OPT_IF_TSOFFSET = 0, 9, 14
# The classic file magics as they appear on disk -> (byte order, timestamp units/s, bytes
# each record header has beyond the standard 16)
_CLASSIC_MAGICS = {
    struct.pack(f"{bo}I", magic): (bo, units, extra)
    for bo in "<>"
    for magic, units, extra in ((_PCAP_MAGIC_US, 10**6, 0), (_PCAP_MAGIC_NS, 10**9, 0),
                                (_PCAP_MAGIC_MODIFIED, 10**6, _MODIFIED_EXTRA))
}

Source: TypeAlias = str | os.PathLike[str] | BinaryIO


class PcapError(UsageError):
    """The capture cannot be read; the message says where and why. Bad input (exit 2)."""


@dataclass(frozen=True, slots=True)
class CapturedPacket:
    index: int  # 1-based frame number, as Wireshark counts
    timestamp: float  # seconds since the epoch (0.0 where the file records none)
    link_type: int  # LINKTYPE_* of the interface the packet was captured on
    data: bytes  # the captured bytes, link-layer header first

    def l2(self) -> tuple[bytes | None, bytes | None, bytes]:
        """(dst MAC, src MAC, rest) where rest starts at the first EtherType field, so an
        802.1Q tag appears as b"\\x81\\x00" + TCI + inner EtherType. Cooked captures have no
        destination (None); a source is None when the capture recorded no address."""
        data = self.data
        if self.link_type == LINKTYPE_ETHERNET:
            if len(data) < 14:
                raise PcapError(f"frame {self.index}: {len(data)} bytes, too short for Ethernet")
            return data[:6], data[6:12], data[12:]
        if self.link_type == LINKTYPE_LINUX_SLL:
            if len(data) < 16:
                raise PcapError(f"frame {self.index}: {len(data)} bytes, too short for SLL")
            halen = min(int.from_bytes(data[4:6], "big"), 8)
            return None, (data[6 : 6 + halen] if halen else None), data[14:]
        if self.link_type == LINKTYPE_LINUX_SLL2:
            if len(data) < 20:
                raise PcapError(f"frame {self.index}: {len(data)} bytes, too short for SLL2")
            halen = min(data[11], 8)
            return None, (data[12 : 12 + halen] if halen else None), data[0:2] + data[20:]
        raise PcapError(f"frame {self.index}: link type {self.link_type} is not Ethernet-like")


@dataclass(frozen=True, slots=True)
class _Interface:
    link_type: int
    snaplen: int
    units_per_second: int
    offset: int


class PcapReader:
    """Iterate over the packets of a pcap or pcapng file (path or binary file object)."""

    def __init__(self, source: Source) -> None:
        if isinstance(source, str | os.PathLike):
            self.name = os.fspath(source)
            try:
                self._file: BinaryIO = open(source, "rb")  # noqa: SIM115 - closed by close()
            except OSError as exc:
                raise PcapError(f"{self.name}: {exc.strerror}") from None
            self._owned = True
        else:
            self.name = str(getattr(source, "name", "<capture>"))
            self._file = source
            self._owned = False
        self._count = 0
        try:
            magic = self._read(4, "file header")
            if magic == struct.pack("<I", _PCAPNG_SHB):
                self.format = "pcapng"
                self._packets = self._pcapng()
            elif magic in _CLASSIC_MAGICS:
                self.format = "pcap"
                self._packets = self._classic(magic)
            else:
                raise self._error(f"not a pcap or pcapng file (starts with {magic.hex()})")
        except BaseException:
            self.close()
            raise

    def __iter__(self) -> Iterator[CapturedPacket]:
        return self._packets

    def close(self) -> None:
        if self._owned:
            self._file.close()

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()

    def _error(self, reason: str) -> PcapError:
        return PcapError(f"{self.name}: {reason}")

    def _read(self, size: int, what: str, allow_eof: bool = False) -> bytes:
        try:
            data = self._file.read(size)
        except OSError as exc:
            raise self._error(f"read error in {what}: {exc.strerror}") from None
        if len(data) != size and not (allow_eof and not data):
            raise self._error(f"truncated {what} (needs {size} bytes, {len(data)} left)")
        return data

    def _packet(self, timestamp: float, link_type: int, data: bytes) -> CapturedPacket:
        self._count += 1
        return CapturedPacket(self._count, timestamp, link_type, data)

    def _classic(self, magic: bytes) -> Iterator[CapturedPacket]:
        bo, units, extra = _CLASSIC_MAGICS[magic]
        header = self._read(20, "file header")
        major, minor, _zone, _sigfigs, _snaplen, network = struct.unpack(f"{bo}HHiIII", header)
        if major != 2:
            raise self._error(f"unsupported pcap version {major}.{minor}")
        link_type = network & 0x0FFFFFFF  # the upper bits describe FCS presence
        record = struct.Struct(f"{bo}IIII{extra}x")
        return self._classic_records(record, units, link_type)

    def _classic_records(
        self, record: struct.Struct, units: int, link_type: int
    ) -> Iterator[CapturedPacket]:
        while True:
            what = f"record header of frame {self._count + 1}"
            header = self._read(record.size, what, allow_eof=True)
            if not header:
                return
            seconds, fraction, caplen, _origlen = record.unpack(header)
            if caplen > MAX_PACKET:
                raise self._error(f"frame {self._count + 1}: length {caplen} is not plausible")
            data = self._read(caplen, f"data of frame {self._count + 1}")
            yield self._packet(seconds + fraction / units, link_type, data)

    def _pcapng(self) -> Iterator[CapturedPacket]:
        return self._pcapng_blocks(self._section_byte_order())

    def _pcapng_blocks(self, bo: str) -> Iterator[CapturedPacket]:
        interfaces: list[_Interface] = []
        while True:
            header = self._read(8, f"block header after frame {self._count}", allow_eof=True)
            if not header:
                return
            if header[:4] == struct.pack("<I", _PCAPNG_SHB):
                bo = self._section_byte_order(header[4:])
                interfaces = []
                continue
            block_type, total = struct.unpack(f"{bo}II", header)
            body = self._block_body(bo, total, block_type)
            if block_type == _IDB:
                interfaces.append(self._interface(bo, body))
            elif block_type in (_EPB, _SPB, _PB):
                yield self._pcapng_packet(bo, block_type, body, interfaces)
            elif block_type in _COUNTED_NON_PACKETS:
                self._count += 1

    def _section_byte_order(self, length_field: bytes | None = None) -> str:
        """Read the rest of a Section Header Block (the type is already consumed)."""
        if length_field is None:
            length_field = self._read(4, "section header")
        bom = self._read(4, "section header")
        if bom == struct.pack("<I", _PCAPNG_BOM):
            bo = "<"
        elif bom == struct.pack(">I", _PCAPNG_BOM):
            bo = ">"
        else:
            raise self._error(f"bad pcapng byte-order magic {bom.hex()}")
        (total,) = struct.unpack(f"{bo}I", length_field)
        if total < 28 or total % 4 or total > _MAX_BLOCK:
            raise self._error(f"section header block length {total} is not valid")
        rest = self._read(total - 12, "section header")
        major = struct.unpack(f"{bo}H", rest[:2])[0]
        if major != 1:
            raise self._error(f"unsupported pcapng version {major}")
        if struct.unpack(f"{bo}I", rest[-4:])[0] != total:
            raise self._error("section header block lengths disagree")
        return bo

    def _block_body(self, bo: str, total: int, block_type: int) -> bytes:
        where = f"block 0x{block_type:x} after frame {self._count}"
        if total < 12 or total % 4 or total > _MAX_BLOCK:
            raise self._error(f"{where}: length {total} is not valid")
        rest = self._read(total - 8, where)
        if struct.unpack(f"{bo}I", rest[-4:])[0] != total:
            raise self._error(f"{where}: leading and trailing lengths disagree")
        return rest[:-4]

    def _interface(self, bo: str, body: bytes) -> _Interface:
        if len(body) < 8:
            raise self._error("interface description block too short")
        link_type, _reserved, snaplen = struct.unpack_from(f"{bo}HHI", body)
        units, offset = 10**6, 0
        pos = 8
        while pos + 4 <= len(body):
            code, length = struct.unpack_from(f"{bo}HH", body, pos)
            value = body[pos + 4 : pos + 4 + length]
            if code == _OPT_END:
                break
            if len(value) != length:
                raise self._error(f"interface option {code} runs past its block")
            if code == _OPT_IF_TSRESOL and length == 1:
                exponent = value[0] & 0x7F
                units = 2**exponent if value[0] & 0x80 else 10**exponent
            elif code == _OPT_IF_TSOFFSET and length == 8:
                (offset,) = struct.unpack(f"{bo}q", value)
            pos += 4 + (length + 3) // 4 * 4
        return _Interface(link_type, snaplen, units, offset)

    def _pcapng_packet(
        self, bo: str, block_type: int, body: bytes, interfaces: list[_Interface]
    ) -> CapturedPacket:
        frame = self._count + 1
        if block_type == _SPB:
            if len(body) < 4:
                raise self._error(f"frame {frame}: simple packet block too short")
            (origlen,) = struct.unpack_from(f"{bo}I", body)
            iface_id, start, timestamp = 0, 4, None
            caplen = min(origlen, len(body) - 4)
            if interfaces and interfaces[0].snaplen:
                caplen = min(caplen, interfaces[0].snaplen)
        else:
            # EPB: interface id, timestamp high, low, captured and original length;
            # the obsolete PB has a 16-bit interface id and a drops count instead.
            fields = f"{bo}IIIII" if block_type == _EPB else f"{bo}HHIIII"
            start = struct.calcsize(fields)
            if len(body) < start:
                raise self._error(f"frame {frame}: packet block too short")
            iface_id, *rest = struct.unpack_from(fields, body)
            if block_type == _PB:
                rest = rest[1:]
            high, low, caplen, _origlen = rest
            if caplen > len(body) - start:
                raise self._error(f"frame {frame}: captured length runs past its block")
            timestamp = high << 32 | low
        if iface_id >= len(interfaces):
            raise self._error(f"frame {frame}: refers to undescribed interface {iface_id}")
        iface = interfaces[iface_id]
        seconds = 0.0 if timestamp is None else iface.offset + timestamp / iface.units_per_second
        return self._packet(seconds, iface.link_type, body[start : start + caplen])


def read_pcap(source: Source) -> list[CapturedPacket]:
    """All packets of a capture file."""
    with PcapReader(source) as reader:
        return list(reader)


class PcapWriter:
    """Write Ethernet frames as classic pcap, nanosecond resolution unless asked otherwise.

    flush=True makes every packet reach the file at once, for captures read while written."""

    def __init__(
        self,
        target: Source,
        *,
        nanosecond: bool = True,
        snaplen: int = MAX_PACKET,
        flush: bool = False,
    ) -> None:
        if not 0 < snaplen <= MAX_PACKET:
            raise ValueError(f"snaplen must be in 1..{MAX_PACKET}, got {snaplen}")
        if isinstance(target, str | os.PathLike):
            self._file: BinaryIO = open(target, "wb")  # noqa: SIM115 - closed by close()
            self._owned = True
        else:
            self._file = target
            self._owned = False
        self._units = 10**9 if nanosecond else 10**6
        self._snaplen = snaplen
        self._flush = flush
        magic = _PCAP_MAGIC_NS if nanosecond else _PCAP_MAGIC_US
        self._file.write(struct.pack("<IHHiIII", magic, 2, 4, 0, 0, snaplen, LINKTYPE_ETHERNET))
        if flush:
            self._file.flush()

    def write(self, frame: bytes, timestamp: float | None = None) -> None:
        """Append one frame; timestamp in seconds since the epoch, now if None."""
        if timestamp is None:
            seconds, fraction = divmod(time.time_ns(), 10**9)
            fraction = fraction * self._units // 10**9
        else:
            if not 0 <= timestamp < 2**32:
                raise ValueError(f"timestamp {timestamp} does not fit a pcap record")
            seconds = math.floor(timestamp)
            fraction = round((timestamp - seconds) * self._units)
            if fraction == self._units:
                seconds, fraction = seconds + 1, 0
        data = frame[: self._snaplen]
        self._file.write(struct.pack("<IIII", seconds, fraction, len(data), len(frame)))
        self._file.write(data)
        if self._flush:
            self._file.flush()

    def close(self) -> None:
        if self._owned:
            self._file.close()
        else:
            self._file.flush()

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()
