"""An in-memory broadcast segment, so runtime and fleet logic can be tested without root,
namespaces or timing noise.

Every link on a hub receives what any other link sends (not its own frames), like stations on
a flooding switch; a link attached with `groups` receives only frames to those destinations,
like a port of a managed switch with static multicast entries (the lab's bridge). Each link
has an eventfd that is readable while frames are queued, so it works with selectors and the
runtime's event loop exactly like a socket.
"""

from __future__ import annotations

import collections
import itertools
import os
import select
import threading
import time
from collections.abc import Iterable

from ied.link.base import Link, LinkError


class MemoryHub:
    """The shared segment; thread-safe."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._links: list[MemoryLink] = []
        self._macs = itertools.count(1)

    def link(self, mac: bytes | None = None, groups: Iterable[bytes] | None = None
             ) -> MemoryLink:
        """Attach a new station; without a MAC it gets a locally administered one. With
        `groups` it receives only frames whose destination is one of them."""
        if mac is None:
            mac = b"\x02\x00" + next(self._macs).to_bytes(4, "big")
        elif len(mac) != 6:
            raise ValueError(f"a MAC address has 6 bytes, got {len(mac)}")
        station = MemoryLink(self, mac, None if groups is None else frozenset(groups))
        with self._lock:
            self._links.append(station)
        return station

    def _deliver(self, sender: MemoryLink, frame: bytes) -> None:
        # Under the lock, so a station cannot close its eventfd while a frame is on its way.
        with self._lock:
            for station in self._links:
                if station is not sender and (station.groups is None
                                              or frame[:6] in station.groups):
                    station._enqueue(frame)

    def _detach(self, station: MemoryLink) -> None:
        with self._lock:
            if station in self._links:
                self._links.remove(station)


class MemoryLink(Link):
    """One station on a MemoryHub. Create it with MemoryHub.link()."""

    def __init__(self, hub: MemoryHub, mac: bytes, groups: frozenset[bytes] | None) -> None:
        self.mac = mac
        self.groups = groups  # the destinations it receives; None: every one
        self._hub = hub
        self._queue: collections.deque[bytes] = collections.deque()
        # Semaphore mode: the counter is the number of queued frames; each read takes one.
        self._event = os.eventfd(0, os.EFD_SEMAPHORE | os.EFD_NONBLOCK | os.EFD_CLOEXEC)
        self._poller = select.poll()
        self._poller.register(self._event, select.POLLIN)
        self._closed = False

    def _enqueue(self, frame: bytes) -> None:
        self._queue.append(frame)
        os.eventfd_write(self._event, 1)

    def fileno(self) -> int:
        if self._closed:
            raise LinkError("memory link is closed")
        return self._event

    def send(self, frame: bytes) -> None:
        if self._closed:
            raise LinkError("send on a closed memory link")
        if len(frame) < 14:
            raise LinkError(f"frame of {len(frame)} bytes is shorter than an Ethernet header")
        self._hub._deliver(self, bytes(frame))

    def recv(self, timeout: float | None = None) -> bytes | None:
        if self._closed:
            raise LinkError("recv on a closed memory link")
        deadline = None if timeout is None else time.monotonic() + timeout
        while True:
            try:
                os.eventfd_read(self._event)
            except BlockingIOError:
                if deadline is None:
                    self._poller.poll()
                    continue
                remaining = deadline - time.monotonic()
                if remaining <= 0 or not self._poller.poll(remaining * 1000.0):
                    return None
                continue
            return self._queue.popleft()

    def close(self) -> None:
        if not self._closed:
            self._closed = True
            self._hub._detach(self)
            os.close(self._event)

    def __repr__(self) -> str:
        return f"MemoryLink(mac={self.mac.hex(':')})"
