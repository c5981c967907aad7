"""Raw Ethernet frames on a Linux interface through one AF_PACKET socket.

Why it is built this way:
- Frames are received through a TPACKET_V2 ring (PACKET_MMAP): a frame already queued costs
  no syscall, and the ring header carries the 802.1Q tag that the kernel strips before a
  packet socket sees a frame. The tag is re-inserted, so callers see the wire bytes (VLAN 0,
  priority-tagged, included). recvmsg() with PACKET_AUXDATA would cost a syscall, a control
  message and, in CPython, an interface-name ioctl for the address on every frame.
- V2 rather than V3: V3 hands over whole blocks, which delays single frames.
- A classic BPF filter keeps every other EtherType in the kernel, and our own outgoing copies
  are dropped there too, so the process wakes only for frames it wants.
- When the ring is full the kernel drops what arrives (a flood): the process is never asked
  for more than it can take, and `statistics()` reports the drops (PACKET_STATISTICS).
- It refuses to open in the root network namespace: test and lab frames must never reach the
  machine's real network unless the operator asked for it.
"""

from __future__ import annotations

import contextlib
import ctypes
import fcntl
import mmap
import os
import platform
import select
import socket
import struct
import sys
import threading
import time
from collections.abc import Callable
from typing import Literal

from ied._accel import fast
from ied.link.base import Link, LinkError
from ied.link.netns import is_root_netns

DEFAULT_ETHERTYPES = (0x88B8, 0x88BA)  # GOOSE, Sampled Values
DEFAULT_RING_BYTES = 1 << 20  # 512 frames of 2 KiB: 100 ms of one 4800/s SV stream

_ETH_P_ALL = 0x0003
_SOL_PACKET = 263
_PACKET_ADD_MEMBERSHIP = 1
_PACKET_MR_ALLMULTI = 2
_PACKET_RX_RING = 5
_PACKET_STATISTICS = 6
_PACKET_VERSION = 10
_PACKET_IGNORE_OUTGOING = 23
_TPACKET_V2 = 1
_SO_ATTACH_FILTER = 26
_SIOCGIFINDEX = 0x8933
_SIOCGIFMTU = 0x8921
_TP_STATUS_USER = 0x01
_TP_STATUS_VLAN_VALID = 0x10
_TP_STATUS_VLAN_TPID_VALID = 0x40
_VLAN_TPIDS = (0x8100, 0x88A8)
_IFNAMSIZ = 16
_MAX_ETHERTYPES = 100  # BPF jump offsets are one byte
_POLL_FAILED = select.POLLERR | select.POLLHUP | select.POLLNVAL

# struct tpacket2_hdr: tp_status, tp_len, tp_snaplen, tp_mac, (tp_net, tp_sec, tp_nsec),
# tp_vlan_tci, tp_vlan_tpid, (padding)
_TPACKET2_HDR = struct.Struct("=IIIH2xIIHH4x")
_TP_TIME = struct.Struct("=II")  # tp_sec, tp_nsec
_TP_TIME_OFFSET = 16
_TPACKET_REQ = struct.Struct("=IIII")  # block size, block count, frame size, frame count
_TPACKET_STATS = struct.Struct("=II")  # tp_packets (passed the filter, drops included), tp_drops
_STATUS_LOW_BYTE = 0 if sys.byteorder == "little" else 3  # holds TP_STATUS_USER
_KERNEL_OWNS = bytes(4)  # TP_STATUS_KERNEL: hand a ring slot back
_FRAME_HEADROOM = 128  # ring slot bytes in front of the frame (header, sockaddr_ll, align)
_MIN_SLOT, _MAX_SLOT, _BLOCK = 2048, 1 << 16, 1 << 16
_TAG = struct.Struct("!HH")
_IFREQ_INT = struct.Struct(f"={_IFNAMSIZ}si20x")

# On x86 (TSO) reading the slot status and then its data in program order is enough. Weakly
# ordered CPUs need an acquire between the two, which Python lacks; a lock release followed
# by an acquire is ordered (RCsc) on arm64, so that stands in for it there.
_FENCE_LOCK = threading.Lock()

# The C ring reader and batch sender where C runs; take_reference below and send in a loop
# are what they must match.
_ring_recv = None if fast is None else fast.ring_recv
_ring_recv_before = None if fast is None else fast.ring_recv_before
RELOOKS = 64  # recv_before: frames keep coming after its look; looks that often, then None
_send_many = None if fast is None else fast.send_many


def _lock_fence() -> None:
    _FENCE_LOCK.acquire()
    _FENCE_LOCK.release()
    _FENCE_LOCK.acquire()
    _FENCE_LOCK.release()


_READ_FENCE: Callable[[], None] | None = (
    None if platform.machine().lower() in {"x86_64", "amd64", "i386", "i686"} else _lock_fence
)

# Classic BPF opcodes (linux/filter.h)
_LD_W_ABS = 0x20
_LD_H_ABS = 0x28
_JEQ_K = 0x15
_JA = 0x05
_RET_K = 0x06
_SKF_AD_PKTTYPE = 0xFFFFF000 + 4  # SKF_AD_OFF + SKF_AD_PKTTYPE


def bpf_program(ethertypes: tuple[int, ...]) -> list[tuple[int, int, int, int]]:
    """Classic BPF accepting the EtherTypes, directly or behind one remaining VLAN tag (the
    kernel strips only the outer tag), and rejecting our own outgoing frames."""
    n = len(ethertypes)
    # Layout: 0 ld pkttype; 1 jeq OUTGOING; 2 ldh [12]; 3..3+n-1 jeq type; 3+n, 4+n jeq TPIDs;
    # 5+n ja reject; 6+n ldh [16]; 7+n..6+2n jeq type; 7+2n reject; 8+2n accept.
    reject, accept = 7 + 2 * n, 8 + 2 * n
    prog = [
        (_LD_W_ABS, 0, 0, _SKF_AD_PKTTYPE),
        (_JEQ_K, reject - 2, 0, socket.PACKET_OUTGOING),
        (_LD_H_ABS, 0, 0, 12),
    ]
    for ethertype in ethertypes:
        prog.append((_JEQ_K, accept - len(prog) - 1, 0, ethertype))
    for tpid in _VLAN_TPIDS:
        prog.append((_JEQ_K, 6 + n - len(prog) - 1, 0, tpid))
    prog.append((_JA, 0, 0, reject - len(prog) - 1))
    prog.append((_LD_H_ABS, 0, 0, 16))
    for ethertype in ethertypes:
        prog.append((_JEQ_K, accept - len(prog) - 1, 0, ethertype))
    prog.append((_RET_K, 0, 0, 0))
    prog.append((_RET_K, 0, 0, 0xFFFFFFFF))
    return prog


def _attach_filter(sock: socket.socket, prog: list[tuple[int, int, int, int]]) -> None:
    insns = b"".join(struct.pack("=HBBI", *insn) for insn in prog)
    buf = ctypes.create_string_buffer(insns, len(insns))
    fprog = struct.pack("@HP", len(prog), ctypes.addressof(buf))
    sock.setsockopt(socket.SOL_SOCKET, _SO_ATTACH_FILTER, fprog)


def _check_iface_name(iface: str) -> bytes:
    name = iface.encode()
    bad_char = any(c in iface for c in "/:") or any(c.isspace() for c in iface)
    if not name or len(name) >= _IFNAMSIZ or bad_char or iface in (".", ".."):
        raise LinkError(f"invalid interface name {iface!r}")
    return name


def _ifreq_int(sock: socket.socket, request: int, name: bytes) -> int:
    return _IFREQ_INT.unpack(fcntl.ioctl(sock, request, _IFREQ_INT.pack(name, 0)))[1]


class RawLink(Link):
    """GOOSE/SV frames on one interface. Open it inside a lab namespace (see
    ied.link.netns.enter_netns); the root namespace is refused unless allow_root_namespace,
    except for loopback `lo`, which reaches no other machine."""

    def __init__(
        self,
        iface: str,
        ethertypes: tuple[int, ...] = DEFAULT_ETHERTYPES,
        allow_root_namespace: bool = False,
        ring_bytes: int = DEFAULT_RING_BYTES,
    ) -> None:
        name = _check_iface_name(iface)
        if not 0 < len(ethertypes) <= _MAX_ETHERTYPES or any(
            not 0x0600 <= t <= 0xFFFF for t in ethertypes
        ):
            raise ValueError(f"need 1..{_MAX_ETHERTYPES} EtherTypes in 0x0600..0xFFFF")
        if iface != "lo" and not allow_root_namespace and is_root_netns():
            raise LinkError(
                f"refusing to open {iface!r} in the root network namespace "
                "(run inside a lab namespace, or allow it explicitly)"
            )
        self.iface = iface
        self.ethertypes = tuple(ethertypes)
        try:
            # Protocol 0 receives nothing until bind(), so no frame slips past the filter.
            sock = socket.socket(socket.AF_PACKET, socket.SOCK_RAW, 0)
        except PermissionError:
            raise LinkError("raw sockets need CAP_NET_RAW (run as root)") from None
        except OSError as exc:
            raise LinkError(f"cannot create a raw socket: {exc.strerror}") from None
        self._sock = sock
        try:
            self._setup(name, ring_bytes)
        except BaseException:
            sock.close()
            raise
        self._fd = sock.fileno()
        self._poller = select.poll()
        self._poller.register(self._fd, select.POLLIN)
        self._fence = _READ_FENCE
        self._slot = 0  # byte offset of the next ring slot to read
        self._packets = self._drops = 0  # the kernel's counts so far (reading resets them)

    def _setup(self, name: bytes, ring_bytes: int) -> None:
        sock = self._sock
        try:
            ifindex = _ifreq_int(sock, _SIOCGIFINDEX, name)
        except OSError as exc:
            raise LinkError(
                f"no interface {self.iface!r} in this network namespace: {exc.strerror}"
            ) from None
        try:
            mtu = _ifreq_int(sock, _SIOCGIFMTU, name)
            _attach_filter(sock, bpf_program(self.ethertypes))
            # Our own transmissions are not for us: do not even queue them (Linux >= 4.20).
            # On older kernels the BPF filter drops them instead.
            with contextlib.suppress(OSError):
                sock.setsockopt(_SOL_PACKET, _PACKET_IGNORE_OUTGOING, 1)
            # GOOSE/SV go to multicast MACs, which a real NIC filters out unless asked.
            sock.setsockopt(
                _SOL_PACKET,
                _PACKET_ADD_MEMBERSHIP,
                struct.pack("=iHH8s", ifindex, _PACKET_MR_ALLMULTI, 0, b""),
            )
            self._map_ring(mtu, ring_bytes)
            # Only ETH_P_ALL taps see the VLAN tag: the kernel clears it (and marks VID != 0
            # as PACKET_OTHERHOST) before delivering to sockets bound to one EtherType.
            sock.bind((self.iface, _ETH_P_ALL))
        except OSError as exc:
            raise LinkError(f"cannot open raw link on {self.iface!r}: {exc.strerror}") from None
        self.mac: bytes = sock.getsockname()[4]

    def _map_ring(self, mtu: int, ring_bytes: int) -> None:
        """Slots hold a whole frame plus one tag (loopback's 64 KiB MTU is capped: longer
        frames arrive truncated and are skipped); slots tile the blocks exactly."""
        slot = _MIN_SLOT
        while slot < _FRAME_HEADROOM + mtu + 18 and slot < _MAX_SLOT:
            slot *= 2
        blocks = max(1, ring_bytes // _BLOCK)
        per_block = _BLOCK // slot
        self._sock.setsockopt(_SOL_PACKET, _PACKET_VERSION, _TPACKET_V2)
        request = _TPACKET_REQ.pack(_BLOCK, blocks, slot, blocks * per_block)
        self._sock.setsockopt(_SOL_PACKET, _PACKET_RX_RING, request)
        self._ring = mmap.mmap(self._sock.fileno(), _BLOCK * blocks)
        self._slot_size = slot
        self._ring_size = _BLOCK * blocks

    def fileno(self) -> int:
        return self._fd

    def send(self, frame: bytes) -> None:
        try:
            self._sock.send(frame)
        except OSError as exc:
            raise LinkError(f"send on {self.iface!r} failed: {exc.strerror}") from None

    def send_all(self, frames: list[bytes]) -> None:
        """Every frame, in order: one sendmmsg where C runs."""
        if _send_many is None or len(frames) < 2:
            for frame in frames:
                self.send(frame)
            return
        try:
            _send_many(self._fd, frames)
        except OSError as exc:
            raise LinkError(f"send on {self.iface!r} failed: {exc.strerror}") from None

    def recv(self, timeout: float | None = None) -> bytes | None:
        deadline: float | None = None
        while True:
            frame = self._take()
            if frame is not None:
                return frame
            if timeout is None:
                self._wait(-1.0)
                continue
            now = time.monotonic()
            if deadline is None:
                deadline = now + timeout
            if now >= deadline or not self._wait((deadline - now) * 1000.0):
                return None

    def recv_absorbing(self, absorb: Callable[[bytes], bool | None] | None,
                       until_ns: int | None = None) -> bytes | None:
        """The next waiting frame that `absorb` does not take (True: taken; None or False:
        left; every frame is offered to it first), or None once the ring is empty. With
        `until_ns`, frames the kernel stamped at or after it stay in the ring (None): a
        reader of two rings takes their frames in the order they arrived (`head_ns`). In C,
        a C `absorb` costs no Python frame."""
        if _ring_recv is None:
            while (frame := self.take_reference(until_ns)) is not None:
                if absorb is None or not absorb(frame):
                    return frame
            return None
        try:
            self._slot, frame = _ring_recv(self._ring, self._slot, self._slot_size,
                                           self._ring_size, absorb,
                                           -1 if until_ns is None else until_ns)
        except ValueError:  # the ring is unmapped
            raise LinkError(f"recv on closed link {self.iface!r}") from None
        return frame

    def recv_before(self, other: RawLink, absorb: Callable[[bytes], bool | None] | None
                    ) -> bytes | Literal[True] | None:
        """This ring's next frame `absorb` does not take that the kernel stamped before
        `other`'s next frame (before now, when `other` is empty); True when `other`'s frame
        came first; None when neither ring has one. A reader of two rings takes their frames
        in the order they reached the port with it; in C, an at-rest wake-up costs one call."""
        if _ring_recv_before is None:
            return self._recv_before_reference(other, absorb)
        try:
            self._slot, got = _ring_recv_before(
                self._ring, self._slot, self._slot_size, self._ring_size,
                other._ring, other._slot, other._slot_size, other._ring_size, absorb)
        except ValueError:  # a ring is unmapped
            raise LinkError(f"recv on closed link {self.iface!r}") from None
        return got

    def _recv_before_reference(self, other: RawLink,
                               absorb: Callable[[bytes], bool | None] | None
                               ) -> bytes | Literal[True] | None:
        """What ring_recv_before (ied/_fastgoose.c) must do alike."""
        for _ in range(RELOOKS):
            # the stamp first: a frame of `other` that comes after this look is later
            looked = time.clock_gettime_ns(time.CLOCK_REALTIME)
            other_at = other.head_ns()
            frame = self.recv_absorbing(absorb, looked if other_at is None else other_at)
            if frame is not None:
                return frame
            if other_at is not None:
                return True
            if self.head_ns() is None:
                return None
            # frames that came after the look: look again
        return None

    def head_ns(self) -> int | None:
        """When the kernel took the next waiting frame (ns of its clock), or None when the
        ring is empty."""
        ring, slot = self._ring, self._slot
        try:
            if not ring[slot + _STATUS_LOW_BYTE] & _TP_STATUS_USER:
                return None
        except ValueError:  # the ring is unmapped
            raise LinkError(f"recv on closed link {self.iface!r}") from None
        if self._fence is not None:
            self._fence()
        seconds, nanoseconds = _TP_TIME.unpack_from(ring, slot + _TP_TIME_OFFSET)
        return seconds * 1_000_000_000 + nanoseconds

    def _take(self) -> bytes | None:
        """The next frame the kernel handed over, or None: in C where built."""
        if _ring_recv is None:
            return self.take_reference()
        try:
            self._slot, frame = _ring_recv(self._ring, self._slot, self._slot_size,
                                           self._ring_size)
        except ValueError:  # the ring is unmapped
            raise LinkError(f"recv on closed link {self.iface!r}") from None
        return frame

    def take_reference(self, until_ns: int | None = None) -> bytes | None:
        """What ring_recv (ied/_fastgoose.c) must do alike: the next whole frame with its
        802.1Q tag put back, its slot handed back; frames longer than a slot (or shorter than
        two MAC addresses) skipped; with `until_ns`, None at the first frame (whole or not)
        the kernel stamped at or after it, left in the ring."""
        ring = self._ring
        while True:
            slot = self._slot
            try:
                ready = ring[slot + _STATUS_LOW_BYTE] & _TP_STATUS_USER
            except ValueError:  # the ring is unmapped
                raise LinkError(f"recv on closed link {self.iface!r}") from None
            if not ready:
                return None
            if self._fence is not None:
                self._fence()
            status, length, snaplen, mac, seconds, nanoseconds, tci, tpid = \
                _TPACKET2_HDR.unpack_from(ring, slot)
            if until_ns is not None and seconds * 1_000_000_000 + nanoseconds >= until_ns:
                return None
            start = slot + mac
            if status & _TP_STATUS_VLAN_VALID:
                if not status & _TP_STATUS_VLAN_TPID_VALID:
                    tpid = 0x8100
                tag = _TAG.pack(tpid, tci)
                frame = ring[start : start + 12] + tag + ring[start + 12 : start + snaplen]
            else:
                frame = ring[start : start + snaplen]
            ring[slot : slot + 4] = _KERNEL_OWNS
            slot += self._slot_size
            self._slot = 0 if slot == self._ring_size else slot
            if snaplen == length and snaplen >= 12:
                return frame

    def statistics(self) -> dict[str, int]:
        """Since the link opened: `packets` the filter let through to the ring, `drops` of
        them the kernel dropped because the ring was full."""
        try:
            raw = self._sock.getsockopt(_SOL_PACKET, _PACKET_STATISTICS, _TPACKET_STATS.size)
        except OSError as exc:
            raise LinkError(f"statistics of {self.iface!r}: {exc.strerror}") from None
        packets, drops = _TPACKET_STATS.unpack(raw)
        self._packets += packets
        self._drops += drops
        return {"packets": self._packets, "drops": self._drops}

    def _wait(self, milliseconds: float) -> bool:
        """Sleep until the kernel hands over a slot; False on timeout."""
        events = self._poller.poll(milliseconds)
        if events and events[0][1] & _POLL_FAILED:
            code = self._sock.getsockopt(socket.SOL_SOCKET, socket.SO_ERROR)
            reason = os.strerror(code) if code else "socket closed"
            raise LinkError(f"recv on {self.iface!r} failed: {reason}")
        return bool(events)

    def close(self) -> None:
        self._ring.close()
        self._sock.close()

    def __repr__(self) -> str:
        return f"RawLink({self.iface!r}, ethertypes={tuple(hex(t) for t in self.ethertypes)})"
