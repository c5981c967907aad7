"""The one event loop of every IED process: frames in -> machines -> frames out, plus timers.

Sources are links (readable file descriptors) and timer owners (anything with
`next_deadline()`); the loop sleeps in select() until the nearest deadline or a frame.
select() takes microsecond timeouts (poll and epoll only milliseconds), so a 4800/s sample
schedule is kept by sleeping, never by spinning a core: a wake-up up to the host's timer
slack (50 us) late costs the schedule nothing, since the next deadline is absolute, while
spinning out the last 100 us before each sample took the 4800/s simulator 0.3 of a core.
Longer waits (a relay between samples) sleep in a poll()
object registered once, which costs the kernel and Python less per wake-up than select().
Frames that are waiting are read before timers are judged.
select.select is called directly: the selectors wrapper costs more Python per wake-up than
the frame it wakes for. SIGTERM and SIGINT stop it cleanly.
"""

from __future__ import annotations

import select
import signal
import time
from collections.abc import Callable
from typing import Protocol

from ied.link.base import Link
from ied.runtime.heap import settle_heap

POLL_FROM = 0.005    # seconds: longer waits sleep in poll() (milliseconds, registered once)


class TimerOwner(Protocol):
    def next_deadline(self) -> float: ...


class Loop:
    def __init__(self, clock: Callable[[], float] = time.monotonic) -> None:
        self.clock = clock
        self._readers: dict[int, Callable[[float], bool | None]] = {}  # a few, microsecond timeouts
        self._timers: list[tuple[TimerOwner, Callable[[float], None]]] = []
        self._poller = select.poll()
        self._stopped = False  # stop() before run() (a SIGTERM during start-up) still counts

    def add_link(self, link: Link, on_frame: Callable[[bytes, float], bool | None]) -> None:
        """Call on_frame(frame, now) for every frame waiting at a wake-up, all with the same
        `now`. It returns False when the frame changed no timer owner's deadline (or only
        put it later), so the loop need not ask them again."""
        def drain(now: float) -> bool:
            changed = False
            while (frame := link.recv(0)) is not None:
                if on_frame(frame, now) is not False:
                    changed = True
            return changed

        self.add_reader(link.fileno(), drain)

    def add_reader(self, fd: int, on_ready: Callable[[float], bool | None]) -> None:
        """Call on_ready(now) whenever fd is readable (a link, a listening socket); it returns
        False when it changed no timer owner's deadline, as on_frame does."""
        if fd in self._readers:
            raise ValueError(f"descriptor {fd} is already watched")
        self._readers[fd] = on_ready
        self._poller.register(fd, select.POLLIN)

    def add_timer(self, owner: TimerOwner, on_due: Callable[[float], None]) -> None:
        self._timers.append((owner, on_due))

    def stop(self, *_: object) -> None:
        self._stopped = True

    def install_signal_handlers(self) -> None:
        signal.signal(signal.SIGTERM, self.stop)
        signal.signal(signal.SIGINT, self.stop)

    def run(self, until: float = float("inf")) -> None:
        """Run until stop() or until the monotonic time `until`. Start-up is over by now,
        so the heap built so far is frozen out of the collector's way."""
        settle_heap()
        clock = self.clock
        wait_readable, readers = select.select, self._readers
        poll = self._poller.poll
        timers = self._timers
        now = clock()
        due = self._next_due()
        while not self._stopped:
            wait = min(due, until) - now
            if wait >= POLL_FROM:  # wakes up to 2 ms early; the next turn meets the deadline
                ready = [fd for fd, _ in poll(min(wait - 0.001, 1.0) * 1000 // 1)]
            else:
                ready, _, _ = wait_readable(readers, (), (), max(wait, 0.0))
            now = clock()
            # Frames before timers: a process the host did not schedule for a while must not
            # call a peer stale whose frame sits in its ring. Deadlines are asked again only
            # when something may have moved one earlier (a timer fired, a frame took Python).
            if ready:
                changed = False
                for fd in ready:
                    if readers[fd](now) is not False:
                        changed = True
                if changed:
                    now = clock()
                    due = self._next_due()
            if due <= now:
                for owner, on_due in timers:
                    if owner.next_deadline() <= now:
                        on_due(now)
                due = self._next_due()
                now = clock()
            if now >= until:  # after the timers due by then, as a caller's schedule expects
                break

    def _next_due(self) -> float:
        return min([owner.next_deadline() for owner, _ in self._timers], default=float("inf"))
