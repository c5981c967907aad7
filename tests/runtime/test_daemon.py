"""The daemon runner on an in-memory link, without root: the node's start frames, its
replies to frames and its polls go out on the link, each output's frames before its
records; the running and stopped lines frame the run; SIGTERM stops it; what the daemon
added is closed, last first, before the link, also when the loop fails."""

from __future__ import annotations

import os
import signal
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any

import pytest
from structlog.testing import capture_logs

from ied.link.base import LinkError
from ied.link.memory import MemoryHub, MemoryLink
from ied.relay.node import Output
from ied.runtime.daemon import Daemon
from ied.runtime.log_events import LogRecord
from ied.runtime.logging import get_logger

HELLO = bytes.fromhex("010ccd010001") + bytes(6) + b"\x88\xb8" + b"hello"
STOP = bytes.fromhex("010ccd010001") + bytes(6) + b"\x88\xb8" + b"stop"


class _Node:
    """Says hello at start, echoes every frame with a record of it, polls once at its first
    deadline; `on_stop` runs when a frame ends in b"stop"."""

    def __init__(self, on_stop: Callable[[], None]) -> None:
        self.on_stop = on_stop
        self.deadline = 0.0
        self.polled: list[float] = []

    def start(self, now: float, utc: float) -> Output:
        return Output(frames=[HELLO])

    def receive(self, frame: bytes, now: float, utc: float) -> Output:
        if frame.endswith(b"stop"):
            self.on_stop()
            return Output()
        return _Reply([frame[:14] + b"echo " + frame[14:]], frame[14:].decode())

    def poll(self, now: float, utc: float) -> Output:
        self.polled.append(now)
        self.deadline = float("inf")
        return Output(frames=[HELLO[:14] + b"polled"])

    def next_deadline(self) -> float:
        return self.deadline


class _Reply(Output):
    def __init__(self, frames: list[bytes], what: str) -> None:
        super().__init__(frames=frames)
        self.what = what

    def records(self) -> Iterator[LogRecord]:
        yield LogRecord("info", "echoed", lambda: {"what": self.what})


@dataclass
class Rig:
    daemon: Daemon
    peer: MemoryLink      # another station on the hub
    station: MemoryLink   # the daemon's link
    logs: list[dict[str, Any]]


@pytest.fixture
def rig() -> Iterator[Rig]:
    """A daemon on a memory hub with a peer, its log captured. The daemon installs SIGTERM
    and SIGINT handlers: the test process gets its own back."""
    saved = {s: signal.getsignal(s) for s in (signal.SIGTERM, signal.SIGINT)}
    hub = MemoryHub()
    peer, station = hub.link(), hub.link()
    try:
        with capture_logs() as logs:
            daemon = Daemon(station, get_logger(), running="test running",
                            stopped="test stopped")
            yield Rig(daemon, peer, station, logs)
    finally:
        for sig, handler in saved.items():
            signal.signal(sig, handler)


def frames(link: MemoryLink) -> list[bytes]:
    return link.recv_many(100, timeout=0)


def test_a_run_sends_start_replies_and_polls_and_logs_between_its_lifecycle_lines(
        rig: Rig) -> None:
    daemon, closed = rig.daemon, []

    def closer(name: str) -> Callable[[], None]:
        def close() -> None:
            rig.station.fileno()  # LinkError once the link is closed: it must still be open
            closed.append(name)
        return close

    daemon.closing(closer("first added"))
    daemon.closing(closer("last added"))
    node = _Node(daemon.loop.stop)
    rig.peer.send(HELLO)
    rig.peer.send(STOP)
    assert daemon.run(node, running={"answer": 42},
                      stopped=lambda wall_s: {"served_s": wall_s}) == 0
    assert frames(rig.peer) == [HELLO, HELLO[:14] + b"echo hello", HELLO[:14] + b"polled"]
    assert len(node.polled) == 1
    logs = rig.logs
    assert [r["event"] for r in logs] == ["test running", "echoed", "test stopped"]
    assert logs[0]["answer"] == 42 and logs[1]["what"] == "hello"
    assert logs[2]["served_s"] >= 0.0
    assert closed == ["last added", "first added"]
    with pytest.raises(LinkError, match="closed"):
        rig.station.fileno()


def test_sigterm_stops_the_daemon_cleanly(rig: Rig) -> None:
    rig.peer.send(STOP)
    code = rig.daemon.run(_Node(lambda: os.kill(os.getpid(), signal.SIGTERM)), running={},
                          stopped=lambda _: {})
    assert code == 0
    assert [r["event"] for r in rig.logs] == ["test running", "test stopped"]


def test_a_timer_of_the_daemons_own_replaces_polling_the_node(rig: Rig) -> None:
    daemon = rig.daemon

    class Once:
        def __init__(self) -> None:
            self.fired: list[float] = []

        def next_deadline(self) -> float:
            return float("inf") if self.fired else 0.0

        def fire(self, now: float) -> None:
            self.fired.append(now)
            daemon.loop.stop()

    node, timer = _Node(daemon.loop.stop), Once()
    daemon.run(node, timer=timer, running={}, stopped=lambda _: {})
    assert len(timer.fired) == 1
    assert node.polled == []


def test_a_failing_loop_still_closes_everything_and_says_it_stopped(rig: Rig) -> None:
    closed: list[bool] = []

    def fail() -> None:
        raise RuntimeError("node failed")

    rig.daemon.closing(lambda: closed.append(True))
    rig.peer.send(STOP)
    with pytest.raises(RuntimeError, match="node failed"):
        rig.daemon.run(_Node(fail), running={}, stopped=lambda _: {})
    assert closed == [True]
    assert rig.logs[-1]["event"] == "test stopped"
    with pytest.raises(LinkError, match="closed"):
        rig.station.fileno()


def test_the_records_of_an_output_wait_for_the_flush(rig: Rig) -> None:
    """A reply's frame is on the link before its record is written."""
    rig.daemon.emit(_Reply([HELLO], "hello"))
    assert frames(rig.peer) == [HELLO]
    assert rig.logs == []
    rig.daemon.records.flush()
    assert [(r["event"], r["what"]) for r in rig.logs] == [("echoed", "hello")]
