from __future__ import annotations

import selectors
import threading

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ied.link.base import Link, LinkError
from ied.link.memory import MemoryHub


def frame(n: int) -> bytes:
    return bytes.fromhex("010ccd010001") + bytes(6) + b"\x88\xb8" + n.to_bytes(4, "big")


def test_a_frame_reaches_every_other_station_but_not_the_sender() -> None:
    hub = MemoryHub()
    a, b, c = hub.link(), hub.link(), hub.link()
    a.send(frame(1))
    assert b.recv(0) == frame(1)
    assert c.recv(0) == frame(1)
    assert a.recv(0) is None
    assert b.recv(0) is None


def test_stations_get_distinct_macs_unless_given_one() -> None:
    hub = MemoryHub()
    macs = {hub.link().mac for _ in range(5)}
    assert len(macs) == 5
    assert all(len(mac) == 6 and mac[0] & 0x02 for mac in macs)  # locally administered
    assert hub.link(b"\x00\x11\x22\x33\x44\x55").mac == b"\x00\x11\x22\x33\x44\x55"
    with pytest.raises(ValueError):
        hub.link(b"\x00")


@given(st.lists(st.integers(0, 2), max_size=40))
def test_each_station_receives_the_others_frames_in_order(senders: list[int]) -> None:
    hub = MemoryHub()
    links = [hub.link() for _ in range(3)]
    for n, sender in enumerate(senders):
        links[sender].send(frame(n))
    for me, link in enumerate(links):
        expected = [frame(n) for n, sender in enumerate(senders) if sender != me]
        assert link.recv_many(100, timeout=0) == expected
        link.close()


def test_fileno_is_readable_exactly_while_frames_are_queued() -> None:
    hub = MemoryHub()
    a, b = hub.link(), hub.link()
    with selectors.DefaultSelector() as sel:
        sel.register(b.fileno(), selectors.EVENT_READ)
        assert sel.select(0) == []
        a.send(frame(1))
        a.send(frame(2))
        assert len(sel.select(0)) == 1
        assert b.recv(0) == frame(1)
        assert len(sel.select(0)) == 1
        assert b.recv(0) == frame(2)
        assert sel.select(0) == []


def test_blocking_recv_wakes_for_a_frame_from_another_thread() -> None:
    hub = MemoryHub()
    a, b = hub.link(), hub.link()
    got: list[bytes | None] = []
    waiting = threading.Thread(target=lambda: got.append(b.recv(None)))
    waiting.start()
    a.send(frame(7))
    waiting.join(5)
    assert got == [frame(7)]


def test_recv_times_out() -> None:
    hub = MemoryHub()
    assert hub.link().recv(0.01) is None


def test_closed_station_leaves_the_hub_and_refuses_use() -> None:
    hub = MemoryHub()
    a, b, c = hub.link(), hub.link(), hub.link()
    with b:
        assert isinstance(b, Link)
    a.send(frame(1))
    assert c.recv(0) == frame(1)
    for use in (lambda: b.send(frame(2)), lambda: b.recv(0), b.fileno):
        with pytest.raises(LinkError, match="closed"):
            use()
    b.close()  # closing twice is harmless


def test_send_refuses_a_runt() -> None:
    with pytest.raises(LinkError, match="shorter than an Ethernet header"):
        MemoryHub().link().send(b"\x01")


def test_a_station_with_groups_receives_only_frames_to_them() -> None:
    hub = MemoryHub()
    sender, everything = hub.link(), hub.link()
    wanted = frame(1)[:6]
    port = hub.link(groups=[wanted])
    other = b"\x01\x0c\xcd\x01\x00\x99" + frame(2)[6:]
    sender.send(frame(1))
    sender.send(other)
    assert port.recv_many(10, timeout=0) == [frame(1)]
    assert everything.recv_many(10, timeout=0) == [frame(1), other]


def test_send_all_sends_in_order_and_recv_absorbing_hands_back_what_is_not_taken() -> None:
    hub = MemoryHub()
    a, b = hub.link(), hub.link()
    a.send_all([frame(n) for n in range(4)])
    taken: list[bytes] = []

    def absorb(f: bytes) -> bool:
        if f[-1] % 2 == 0:
            taken.append(f)
            return True
        return False

    assert b.recv_absorbing(absorb) == frame(1)
    assert b.recv_absorbing(absorb) == frame(3)
    assert b.recv_absorbing(absorb) is None
    assert taken == [frame(0), frame(2)]
