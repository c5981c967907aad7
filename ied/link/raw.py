"""Raw Ethernet frames on a Linux interface through one AF_PACKET socket.

Why it is built this way:
- The kernel strips the 802.1Q tag before a packet socket sees a received frame; the tag
  comes back through PACKET_AUXDATA and is re-inserted, so callers see the wire bytes (VLAN 0,
  priority-tagged, included).
- A classic BPF filter keeps every other EtherType in the kernel, and our own outgoing copies
  are dropped there too, so the process wakes only for frames it wants.
- The socket stays blocking; polls use MSG_DONTWAIT per call. A blocking recv is then one
  syscall and a poll is one syscall, which keeps the hot path close to a bare socket.
- It refuses to open in the root network namespace: test and lab frames must never reach the
  machine's real network unless the operator asked for it.
"""

from __future__ import annotations

import contextlib
import ctypes
import fcntl
import select
import socket
import struct
import time

from ied.link.base import Link, LinkError
from ied.link.netns import is_root_netns

DEFAULT_ETHERTYPES = (0x88B8, 0x88BA)  # GOOSE, Sampled Values

_ETH_P_ALL = 0x0003
_SOL_PACKET = 263
_PACKET_ADD_MEMBERSHIP = 1
_PACKET_MR_ALLMULTI = 2
_PACKET_AUXDATA = 8
_PACKET_IGNORE_OUTGOING = 23
_SO_ATTACH_FILTER = 26
_SIOCGIFINDEX = 0x8933
_SIOCGIFMTU = 0x8921
_TP_STATUS_VLAN_VALID = 0x10
_TP_STATUS_VLAN_TPID_VALID = 0x40
_VLAN_TPIDS = (0x8100, 0x88A8)
_IFNAMSIZ = 16
_MAX_ETHERTYPES = 100  # BPF jump offsets are one byte

# struct tpacket_auxdata: tp_status, tp_len, tp_snaplen, tp_mac, tp_net, tp_vlan_tci, tp_vlan_tpid
_AUXDATA = struct.Struct("=I12xHH")
_ANC_SPACE = socket.CMSG_SPACE(20)
_TAG = struct.Struct("!HH")
_IFREQ_INT = struct.Struct(f"={_IFNAMSIZ}si20x")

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
        rcvbuf: int | None = None,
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
        try:
            self._setup(sock, name, rcvbuf)
        except BaseException:
            sock.close()
            raise
        self._sock = sock
        self._fd = sock.fileno()
        self._poller = select.poll()
        self._poller.register(self._fd, select.POLLIN)

    def _setup(self, sock: socket.socket, name: bytes, rcvbuf: int | None) -> None:
        try:
            ifindex = _ifreq_int(sock, _SIOCGIFINDEX, name)
        except OSError as exc:
            raise LinkError(
                f"no interface {self.iface!r} in this network namespace: {exc.strerror}"
            ) from None
        try:
            mtu = _ifreq_int(sock, _SIOCGIFMTU, name)
            _attach_filter(sock, bpf_program(self.ethertypes))
            sock.setsockopt(_SOL_PACKET, _PACKET_AUXDATA, 1)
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
            if rcvbuf is not None:
                sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUFFORCE, rcvbuf)
            # Only ETH_P_ALL taps see the VLAN tag: the kernel clears it (and marks VID != 0
            # as PACKET_OTHERHOST) before delivering to sockets bound to one EtherType.
            sock.bind((self.iface, _ETH_P_ALL))
        except OSError as exc:
            raise LinkError(f"cannot open raw link on {self.iface!r}: {exc.strerror}") from None
        self.mac: bytes = sock.getsockname()[4]
        self._bufsize = mtu + 18  # Ethernet header, plus one inner tag the kernel leaves in place

    def fileno(self) -> int:
        return self._fd

    def send(self, frame: bytes) -> None:
        try:
            self._sock.send(frame)
        except OSError as exc:
            raise LinkError(f"send on {self.iface!r} failed: {exc.strerror}") from None

    def recv(self, timeout: float | None = None) -> bytes | None:
        sock = self._sock
        wait_flag = 0 if timeout is None else socket.MSG_DONTWAIT
        deadline: float | None = None
        while True:
            try:
                data, anc, flags, _ = sock.recvmsg(self._bufsize, _ANC_SPACE, wait_flag)
            except BlockingIOError:
                now = time.monotonic()
                if deadline is None:
                    deadline = now + (timeout or 0.0)
                if now >= deadline or not self._poller.poll((deadline - now) * 1000.0):
                    return None
                continue
            except OSError as exc:
                raise LinkError(f"recv on {self.iface!r} failed: {exc.strerror}") from None
            if flags & socket.MSG_TRUNC:
                continue  # longer than the interface MTU allows: not a frame we can use
            # PACKET_AUXDATA is the only control message enabled, so it is anc[0].
            status, tci, tpid = _AUXDATA.unpack_from(anc[0][2])
            if status & _TP_STATUS_VLAN_VALID:
                if not status & _TP_STATUS_VLAN_TPID_VALID:
                    tpid = 0x8100
                return data[:12] + _TAG.pack(tpid, tci) + data[12:]
            return data

    def close(self) -> None:
        self._sock.close()

    def __repr__(self) -> str:
        return f"RawLink({self.iface!r}, ethertypes={tuple(hex(t) for t in self.ethertypes)})"
