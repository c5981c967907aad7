"""The event loop: readers fire when their descriptor is readable, timers at their deadline,
each timer owner is asked again after it fired, and `until` or stop() ends the run."""

from __future__ import annotations

import os
import socket
import time

import pytest

from ied.runtime.loop import Loop


class _Timer:
    def __init__(self, at: float) -> None:
        self.at = at
        self.fired: list[float] = []

    def next_deadline(self) -> float:
        return self.at

    def due(self, now: float) -> None:
        self.fired.append(now)
        self.at = float("inf") if len(self.fired) == 3 else self.at + 0.001


class _StepClock:
    """A clock that moves 1 ms per reading, so the test does not depend on the host's pace."""

    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        self.now += 0.001
        return self.now


def test_a_timer_fires_at_each_deadline_it_names() -> None:
    loop = Loop(clock=_StepClock())
    timer = _Timer(0.010)
    loop.add_timer(timer, timer.due)
    loop.run(until=0.030)
    assert len(timer.fired) == 3
    assert all(t >= at for t, at in zip(timer.fired, (0.010, 0.011, 0.012), strict=True))


def test_a_reader_gets_its_bytes_and_can_stop_the_loop() -> None:
    a, b = socket.socketpair()
    with a, b:
        loop = Loop()
        got: list[bytes] = []

        def on_ready(now: float) -> None:
            got.append(b.recv(100))
            loop.stop()

        loop.add_reader(b.fileno(), on_ready)
        a.send(b"frame")
        loop.run(until=time.monotonic() + 5)
    assert got == [b"frame"]


def test_a_descriptor_is_watched_once() -> None:
    r, w = os.pipe()
    try:
        loop = Loop()
        loop.add_reader(r, lambda now: None)
        with pytest.raises(ValueError, match="already watched"):
            loop.add_reader(r, lambda now: None)
    finally:
        os.close(r)
        os.close(w)


def test_a_timer_due_when_the_loop_starts_late_still_fires_before_until_ends_it() -> None:
    """A caller's schedule starts before run() (which settles the heap first): what was due
    by then still fires once before `until` stops the loop."""
    clock = _StepClock()
    loop = Loop(clock=clock)
    timer = _Timer(0.001)
    loop.add_timer(timer, timer.due)
    clock.now = 0.050
    loop.run(until=0.020)
    assert len(timer.fired) == 1


def test_frames_waiting_are_read_before_a_due_timer_fires() -> None:
    """A process woken late reads its ring before judging deadlines (docs/pacing.md)."""
    a, b = socket.socketpair()
    with a, b:
        order: list[str] = []
        loop = Loop()
        timer = _Timer(0.0)  # long due

        def on_due(now: float) -> None:
            order.append("timer")
            timer.at = float("inf")
            loop.stop()

        loop.add_reader(b.fileno(), lambda now: order.append(f"frame {b.recv(10)!r}"))
        loop.add_timer(timer, on_due)
        a.send(b"x")
        loop.run(until=time.monotonic() + 5)
    assert order == ["frame b'x'", "timer"]


def test_a_stop_before_run_is_not_forgotten() -> None:
    """A SIGTERM between a daemon's start-up and its loop (run() settles the heap first)
    must still end the loop at once."""
    loop = Loop(clock=_StepClock())
    timer = _Timer(0.001)
    loop.add_timer(timer, timer.due)
    loop.stop()
    loop.run(until=10.0)
    assert timer.fired == []
