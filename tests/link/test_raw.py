from __future__ import annotations

import selectors
import socket
import struct
import subprocess
import sys
import time
from collections.abc import Callable

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ied._accel import WHY_PYTHON, fast
from ied.fleet.lab import Host, Lab
from ied.link import raw
from ied.link.base import Link, LinkError
from ied.link.netns import enter_netns, is_root_netns
from ied.link.raw import RawLink

GOOSE, SV = 0x88B8, 0x88BA
GROUP = bytes.fromhex("010ccd010001")


def ethernet(
    src: bytes, ethertype: int, payload: bytes, tag: tuple[int, int] | None = None
) -> bytes:
    """A frame as on the wire; tag is (TPID, TCI)."""
    vlan = b"" if tag is None else struct.pack("!HH", *tag)
    return GROUP + src + vlan + struct.pack("!H", ethertype) + payload


def tci(priority: int, vlan_id: int, dei: int = 0) -> int:
    return priority << 13 | dei << 12 | vlan_id


def pair(lab: Lab, ethertypes: tuple[int, ...] = (GOOSE, SV)) -> tuple[RawLink, RawLink]:
    a, b = lab.add_host("a"), lab.add_host("b")
    return a.socket(ethertypes), b.socket(ethertypes)


# --- root namespace safety ---------------------------------------------------------------


def test_refuses_eth0_in_the_root_namespace_without_creating_a_socket(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    if not is_root_netns():
        pytest.skip("the suite is not running in the root network namespace")
    created: list[tuple[object, ...]] = []

    def no_socket(*args: object) -> None:
        created.append(args)
        raise AssertionError("RawLink created a socket in the root namespace")

    monkeypatch.setattr(raw.socket, "socket", no_socket)
    with pytest.raises(LinkError, match="root network namespace"):
        RawLink("eth0")
    assert created == []  # no socket, so nothing can have been sent


def test_session_guard_stops_a_raw_bind_in_the_root_namespace() -> None:
    if not is_root_netns():
        pytest.skip("the suite is not running in the root network namespace")
    with socket.socket(socket.AF_PACKET, socket.SOCK_RAW, 0) as sock:
        with pytest.raises(pytest.fail.Exception, match="root network namespace"):
            sock.bind(("eth0", 0))
        # Addressed sends raise the same audit events; raise them without a real send.
        for event in ("socket.sendto", "socket.sendmsg"):
            with pytest.raises(pytest.fail.Exception, match="root network namespace"):
                sys.audit(event, sock, ("eth0", GOOSE))
        sys.audit("socket.sendto", sock, ("lo", GOOSE))  # loopback stays allowed


def test_loopback_is_allowed_in_the_root_namespace() -> None:
    experimental = 0x88B5  # IEEE local experimental: no GOOSE/SV listener on lo takes it
    with RawLink("lo", (experimental,)) as tx, RawLink("lo", (experimental,)) as rx:
        assert isinstance(tx, Link)
        frame = ethernet(tx.mac, experimental, f"lo-{time.monotonic_ns()}".encode().ljust(46))
        tx.send(frame)
        deadline = time.monotonic() + 2.0
        while (got := rx.recv(max(0.0, deadline - time.monotonic()))) not in (frame, None):
            pass  # frames of other users of lo
        assert got == frame


@pytest.mark.parametrize("name", ["", "x" * 16, "a/b", "a b", "a:b"])
def test_invalid_interface_names(name: str) -> None:
    with pytest.raises(LinkError, match="invalid interface name"):
        RawLink(name)


@pytest.mark.parametrize("ethertypes", [(), (0x0800, 0x05FF), (0x10000,)])
def test_invalid_ethertypes(ethertypes: tuple[int, ...]) -> None:
    with pytest.raises(ValueError, match="EtherTypes"):
        RawLink("lo", ethertypes)


# --- frames between two lab hosts --------------------------------------------------------


@pytest.mark.netns
def test_missing_interface_in_a_lab_namespace(lab: Lab) -> None:
    host = lab.add_host("a")
    with enter_netns(host.netns), pytest.raises(LinkError, match="no interface 'eth1'"):
        RawLink("eth1")


@pytest.mark.netns
def test_link_knows_its_mac(lab: Lab) -> None:
    host = lab.add_host("a")
    with host.socket() as link:
        assert link.mac == host.mac


@pytest.mark.netns
@pytest.mark.parametrize(
    "tag",
    [None, (0x8100, tci(4, 10)), (0x8100, tci(6, 0)), (0x8100, tci(7, 4094, dei=1))],
    ids=["untagged", "vlan10-prio4", "vlan0-prio6", "vlan4094-dei"],
)
def test_frames_arrive_as_sent_with_the_tag_restored(lab: Lab, tag: tuple[int, int] | None) -> None:
    a, b = pair(lab)
    frames = [ethernet(a.mac, GOOSE, bytes([n]) * 80, tag) for n in range(5)]
    frames.append(ethernet(a.mac, SV, b"sv" * 40, tag))
    for frame in frames:
        a.send(frame)
    assert [b.recv(2.0) for _ in frames] == frames
    assert a.recv(0) is None  # its own frames do not come back to the sender


@pytest.mark.netns
@pytest.mark.parametrize("tag", [None, (0x8100, tci(4, 10))], ids=["untagged", "tagged"])
def test_unrelated_ethertypes_are_filtered_in_the_kernel(
    lab: Lab, tag: tuple[int, int] | None
) -> None:
    a, b = pair(lab, ethertypes=(GOOSE,))
    for ethertype in (0x0800, 0x88B9, SV):
        a.send(ethernet(a.mac, ethertype, b"n" * 50, tag))
    marker = ethernet(a.mac, GOOSE, b"marker".ljust(50), tag)
    a.send(marker)
    assert b.recv(2.0) == marker  # the unrelated frames, sent first, never reached us
    assert b.recv(0) is None


@pytest.mark.netns
def test_double_tagged_frame_keeps_both_tags(lab: Lab) -> None:
    a, b = pair(lab)
    inner = struct.pack("!HH", 0x8100, tci(4, 10))
    frame = ethernet(a.mac, GOOSE, b"q" * 50, tag=(0x88A8, tci(3, 100)))
    frame = frame[:16] + inner + frame[16:]
    a.send(frame)
    assert b.recv(2.0) == frame


@pytest.mark.netns
def test_recv_timeouts(lab: Lab) -> None:
    a, b = pair(lab)
    assert b.recv(0) is None
    started = time.monotonic()
    assert b.recv(0.05) is None
    assert time.monotonic() - started >= 0.05
    frame = ethernet(a.mac, GOOSE, b"t" * 50)
    a.send(frame)
    assert b.recv(None) == frame


@pytest.mark.netns
def test_fileno_becomes_readable_and_recv_many_drains_in_order(lab: Lab) -> None:
    a, b = pair(lab)
    frames = [ethernet(a.mac, GOOSE, n.to_bytes(2, "big") * 30) for n in range(20)]
    with selectors.DefaultSelector() as sel:
        sel.register(b.fileno(), selectors.EVENT_READ)
        assert sel.select(0) == []
        for frame in frames:
            a.send(frame)
        assert sel.select(2.0)
    got: list[bytes] = []
    while len(got) < len(frames):
        batch = b.recv_many(8, timeout=2.0)
        assert 1 <= len(batch) <= 8
        got += batch
    assert got == frames
    assert b.recv_many(8, timeout=0) == []


@pytest.mark.netns
def test_send_and_recv_on_a_closed_link_raise_link_error(lab: Lab) -> None:
    a, _ = pair(lab)
    a.close()
    with pytest.raises(LinkError):
        a.send(ethernet(GROUP, GOOSE, b"x" * 50))
    with pytest.raises(LinkError):
        a.recv(0)


@pytest.mark.netns
def test_send_rejects_a_runt(lab: Lab) -> None:
    a, _ = pair(lab)
    with pytest.raises(LinkError, match="send on 'eth0' failed"):
        a.send(b"\x01\x02")


@pytest.fixture
def hosts(lab: Lab) -> tuple[Host, Host]:
    return lab.add_host("a"), lab.add_host("b")


@pytest.mark.netns
@settings(
    max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(
    tpid=st.sampled_from([None, 0x8100, 0x88A8]),
    priority=st.integers(0, 7),
    dei=st.integers(0, 1),
    vlan_id=st.integers(0, 4095),
    ethertype=st.sampled_from([GOOSE, SV]),
    payload=st.binary(min_size=46, max_size=1496),
)
def test_any_tag_round_trips(
    hosts: tuple[Host, Host],
    tpid: int | None,
    priority: int,
    dei: int,
    vlan_id: int,
    ethertype: int,
    payload: bytes,
) -> None:
    a, b = (host.socket() for host in hosts)
    with a, b:
        tag = None if tpid is None else (tpid, tci(priority, vlan_id, dei))
        frame = ethernet(hosts[0].mac, ethertype, payload, tag)
        a.send(frame)
        assert b.recv(2.0) == frame


# --- the receive ring ----------------------------------------------------------------------


@pytest.mark.netns
def test_ring_wraps_around_and_a_burst_beyond_it_loses_only_the_excess(lab: Lab) -> None:
    a, b = lab.add_host("a"), lab.add_host("b")
    tx, rx = a.socket(), b.socket(ring_bytes=1 << 16)  # one block: 32 slots of 2 KiB
    slots = 32
    for burst in range(3):  # three times round the ring
        frames = [ethernet(a.mac, GOOSE, bytes([burst, n]) * 30) for n in range(slots)]
        for frame in frames:
            tx.send(frame)
        assert [rx.recv(2.0) for _ in frames] == frames
    overflow = [ethernet(a.mac, GOOSE, n.to_bytes(2, "big") * 30) for n in range(slots + 10)]
    for frame in overflow:
        tx.send(frame)
    assert rx.recv_many(100, timeout=2.0) == overflow[:slots]
    assert rx.statistics() == {"packets": 4 * slots + 10, "drops": 10}  # what was lost
    after = ethernet(a.mac, GOOSE, b"after the overflow".ljust(50))
    tx.send(after)
    assert rx.recv(2.0) == after
    assert rx.statistics() == {"packets": 4 * slots + 11, "drops": 10}  # counts add up


@pytest.mark.netns
def test_a_frame_longer_than_a_ring_slot_is_skipped(lab: Lab) -> None:
    a, b = lab.add_host("a"), lab.add_host("b")
    tx, small = a.socket(), b.socket()  # 2 KiB slots for the 1500-byte MTU
    devices = [(lab.bridge_netns, dev) for dev in (a.port, b.port, lab.bridge)]
    for netns, dev in [*devices, (a.netns, "eth0"), (b.netns, "eth0")]:
        subprocess.run(["ip", "-n", netns, "link", "set", dev, "mtu", "9000"], check=True)
    large = b.socket()  # opened after the change: slots sized for 9000
    jumbo = ethernet(a.mac, GOOSE, b"j" * 4000)
    normal = ethernet(a.mac, GOOSE, b"n" * 50)
    tx.send(jumbo)
    tx.send(normal)
    assert large.recv(2.0) == jumbo  # it did reach host b
    assert small.recv(2.0) == normal


@pytest.mark.netns
def test_interface_going_down_is_a_link_error(lab: Lab) -> None:
    host = lab.add_host("a")
    link = host.socket()
    subprocess.run(["ip", "-n", host.netns, "link", "set", "eth0", "down"], check=True)
    with pytest.raises(LinkError, match="Network is down"):
        link.recv(2.0)


@pytest.mark.netns
def test_weakly_ordered_cpu_read_fence_path(lab: Lab) -> None:
    a, b = pair(lab)
    b._fence = raw._lock_fence  # what non-x86 machines use; exercised here on any CPU
    frame = ethernet(a.mac, GOOSE, b"fenced".ljust(50), (0x8100, tci(4, 10)))
    a.send(frame)
    assert b.recv(2.0) == frame


def test_send_all_puts_every_frame_on_the_wire_in_order(lab: Lab) -> None:
    """One sendmmsg for a sample's frames (more than one batch here), tags kept."""
    a, b = pair(lab)
    frames = [ethernet(a.mac, SV, n.to_bytes(2, "big") * 40, (0x8100, tci(4, 20)))
              for n in range(150)]
    a.send_all(frames)
    got = []
    while (frame := b.recv(2.0)) is not None and len(got) < len(frames):
        got.append(frame)
    assert got == frames


def test_recv_absorbing_offers_every_frame_and_returns_the_first_not_taken(lab: Lab) -> None:
    a, b = pair(lab)
    frames = [ethernet(a.mac, GOOSE, n.to_bytes(2, "big") * 30) for n in range(10)]
    for frame in frames:
        a.send(frame)
    assert b.recv(2.0) == frames[0]
    offered: list[bytes] = []

    def absorb(frame: bytes) -> bool:
        offered.append(frame)
        return frame != frames[6]

    got = []
    deadline = time.monotonic() + 2.0
    while len(offered) < 9 and time.monotonic() < deadline:  # until the ring has them all
        frame = b.recv_absorbing(absorb)
        if frame is not None:
            got.append(frame)
    assert offered == frames[1:] and got == [frames[6]]
    assert b.recv_absorbing(absorb) is None


# -- the C ring reader against take_reference, on rings laid out by hand -------------------

_SLOT, _SLOTS = 2048, 8
_HDR = struct.Struct("=IIIH2x8xHH4x")  # tpacket2_hdr as raw.py reads it
_RING_FRAME = st.tuples(
    st.binary(min_size=0, max_size=200),              # the frame as the kernel stored it
    st.booleans(),                                     # the kernel handed the slot over
    st.sampled_from([None, 0x8100, 0x88A8, 0]),        # VLAN tag stripped (0: TPID unknown)
    st.integers(0, 0xFFFF),                            # its TCI
    st.booleans(),                                     # longer than the slot (truncated)
)


def _ring(frames: list[tuple[bytes, bool, int | None, int, bool]]) -> bytearray:
    ring = bytearray(_SLOT * _SLOTS)
    for i, (data, ready, tpid, tci, truncated) in enumerate(frames[:_SLOTS]):
        status = 0x01 if ready else 0
        if tpid is not None:
            status |= 0x10 | (0x40 if tpid else 0)
        mac = 80
        length = len(data) + (100 if truncated else 0)
        _HDR.pack_into(ring, i * _SLOT, status, length, len(data), mac, tci, tpid or 0)
        ring[i * _SLOT + mac : i * _SLOT + mac + len(data)] = data
    return ring


def _reader(ring: bytearray) -> RawLink:
    link = object.__new__(RawLink)  # only the ring: no socket
    link.iface, link._ring, link._slot = "test", ring, 0
    link._slot_size, link._ring_size, link._fence = _SLOT, len(ring), None
    return link


@pytest.mark.skipif(fast is None, reason=f"C against Python: {WHY_PYTHON}")
@given(frames=st.lists(_RING_FRAME, max_size=_SLOTS), start=st.integers(0, _SLOTS - 1))
def test_the_c_ring_reader_takes_what_the_reference_takes(
        frames: list[tuple[bytes, bool, int | None, int, bool]], start: int) -> None:
    ours, theirs = _reader(_ring(frames)), _reader(_ring(frames))
    ours._slot = theirs._slot = start * _SLOT
    for _ in range(_SLOTS + 1):
        got, want = ours._take(), theirs.take_reference()
        assert got == want
        assert (ours._slot, bytes(ours._ring)) == (theirs._slot, bytes(theirs._ring))
        if want is None:
            break


_TIMED_HDR = struct.Struct("=IIIH2xIIHH4x")  # with tp_sec, tp_nsec
_STAMP = st.tuples(st.integers(0, 3), st.integers(0, 999_999_999), st.booleans())


def _timed_ring(stamps: list[tuple[int, int, bool]]) -> bytearray:
    """Ready frames stamped (seconds, nanoseconds) by the kernel, slot after slot; a
    truncated one (longer than its slot) is skipped by a reader."""
    ring = bytearray(_SLOT * _SLOTS)
    for i, (seconds, nanoseconds, truncated) in enumerate(stamps[:_SLOTS]):
        data = GROUP + bytes(6) + struct.pack("!H", SV) + bytes([i]) * 40
        _TIMED_HDR.pack_into(ring, i * _SLOT, 0x01, len(data) + (100 if truncated else 0),
                             len(data), 80, seconds, nanoseconds, 0, 0)
        ring[i * _SLOT + 80 : i * _SLOT + 80 + len(data)] = data
    return ring


@given(stamps=st.lists(_STAMP, min_size=1, max_size=_SLOTS),
       until=st.one_of(st.none(), st.integers(0, 4_000_000_000)))
def test_a_bound_leaves_every_frame_stamped_at_or_after_it_in_the_ring(
        stamps: list[tuple[int, int, bool]], until: int | None) -> None:
    link = _reader(_timed_ring(stamps))
    first = stamps[0][0] * 1_000_000_000 + stamps[0][1]
    assert link.head_ns() == first
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(raw, "_ring_recv", None)
        frame = link.recv_absorbing(None, until)
    if until is not None and first >= until:
        assert frame is None and link._slot == 0 and link.head_ns() == first  # left
    elif not stamps[0][2]:
        assert frame is not None and frame[14] == 0 and link._slot == _SLOT


@pytest.mark.skipif(fast is None, reason=f"C against Python: {WHY_PYTHON}")
@given(stamps=st.lists(_STAMP, max_size=_SLOTS),
       until=st.integers(0, 4_000_000_000), taken=st.sets(st.integers(0, _SLOTS - 1)))
def test_the_c_ring_reader_keeps_the_bound_as_the_reference_does(
        stamps: list[tuple[int, int, bool]], until: int, taken: set[int]) -> None:
    ours, theirs = _reader(_timed_ring(stamps)), _reader(_timed_ring(stamps))
    offered: dict[str, list[int]] = {"C": [], "Python": []}

    def absorb(who: str) -> Callable[[bytes], bool]:
        def take(frame: bytes) -> bool:
            offered[who].append(frame[14])
            return frame[14] in taken
        return take

    ours_c, theirs_py = absorb("C"), absorb("Python")
    for _ in range(_SLOTS + 1):
        got = ours.recv_absorbing(ours_c, until)
        with pytest.MonkeyPatch.context() as patch:
            patch.setattr(raw, "_ring_recv", None)
            want = theirs.recv_absorbing(theirs_py, until)
        assert got == want and ours._slot == theirs._slot
        if want is None:
            break
    assert offered["C"] == offered["Python"]


def _in_order(sv: RawLink, goose: RawLink, taken: set[int], offered: list[int]) -> list[bytes]:
    """What a relay's reader takes from the two rings, in the order it takes it."""
    def absorb(frame: bytes) -> bool:
        offered.append(frame[14])
        return frame[14] in taken

    got: list[bytes] = []
    for _ in range(2 * _SLOTS + 1):
        frame = sv.recv_before(goose, absorb)
        if frame is True and (frame := goose.recv_absorbing(None)) is None:
            continue  # its head was a frame longer than its slot, skipped
        if frame is None:
            break
        got.append(frame)
    return got


@pytest.mark.skipif(fast is None, reason=f"C against Python: {WHY_PYTHON}")
@given(sv_stamps=st.lists(_STAMP, max_size=_SLOTS), goose_stamps=st.lists(_STAMP, max_size=_SLOTS),
       taken=st.sets(st.integers(0, _SLOTS - 1)))
def test_the_c_two_ring_reader_takes_what_the_reference_takes_in_its_order(
        sv_stamps: list[tuple[int, int, bool]], goose_stamps: list[tuple[int, int, bool]],
        taken: set[int]) -> None:
    """Samples stamped before the GOOSE ring's head first (the at-rest ones absorbed), then
    that GOOSE frame; with GOOSE empty, every sample stamped before now."""
    offered: dict[str, list[int]] = {"C": [], "Python": []}
    ours = _in_order(_reader(_timed_ring(sv_stamps)), _reader(_timed_ring(goose_stamps)),
                     taken, offered["C"])
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(raw, "_ring_recv", None)
        patch.setattr(raw, "_ring_recv_before", None)
        theirs = _in_order(_reader(_timed_ring(sv_stamps)), _reader(_timed_ring(goose_stamps)),
                           taken, offered["Python"])
    assert ours == theirs and offered["C"] == offered["Python"]
    whole = sum(not truncated for *_, truncated in sv_stamps + goose_stamps)
    assert len(theirs) == whole - len({i for i in taken if i < len(sv_stamps)
                                       and not sv_stamps[i][2]})


@pytest.mark.netns
def test_two_rings_read_by_their_heads_stamps_give_the_wire_order(lab: Lab) -> None:
    """A relay's reader: the SV ring up to the GOOSE ring's head, then that GOOSE frame."""
    a, b = lab.add_host("a"), lab.add_host("b")
    sender = a.socket((GOOSE, SV))
    goose, sv = b.socket((GOOSE,)), b.socket((SV,))
    frames = [ethernet(sender.mac, GOOSE if n % 3 == 0 else SV, n.to_bytes(2, "big") * 30)
              for n in range(30)]
    sender.send_all(frames)
    deadline = time.monotonic() + 2.0
    got: list[bytes] = []
    while len(got) < len(frames) and time.monotonic() < deadline:
        frame = sv.recv_before(goose, None)
        if frame is True:
            frame = goose.recv(0)
        if frame is not None:
            got.append(frame)
    assert got == frames
