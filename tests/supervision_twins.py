"""Driving a subscriber's C supervision and its Python reference side by side: the shared
half of tests/goose/test_supervise_fastpath.py and tests/sv/test_supervise_fastpath.py."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from typing import Any, TypeVar

from ied.supervision import FrameSubscriber, WireEvent

Spec = TypeVar("Spec")


def timed(sequence: Iterable[tuple[float, Spec | None]], to_frame: Callable[[Spec], bytes]
          ) -> Iterator[tuple[float, bytes | None]]:
    """(time since the last step, frame spec or None) -> (time, frame bytes or None)."""
    now = 0.0
    for step, spec in sequence:
        now += step
        yield now, None if spec is None else to_frame(spec)


def as_reference(sub: FrameSubscriber) -> FrameSubscriber:
    """The same subscriber, made to supervise with its Python reference only."""
    sub.supervise = sub.supervise_reference  # type: ignore[attr-defined,method-assign]
    return sub


def replay_on_both(fast: FrameSubscriber, ref: FrameSubscriber,
                   steps: Iterable[tuple[float, bytes | None]],
                   state: Callable[[Any], object]) -> None:
    """Feed the same frames (None: a timer poll) at the same times to both; they must agree
    on every event and its type, on the stream state after each step, and on the counts."""
    for now, raw in steps:
        if raw is None:
            assert fast.poll(now) == ref.poll(now)
            continue
        got, want = fast.receive(raw, now), ref.receive(raw, now)
        assert got == want
        assert [type(e) for e in got] == [type(e) for e in want]
        assert state(fast) == state(ref)
    assert fast.counts == ref.counts


def receive_without_reference(sub: FrameSubscriber, raw: bytes) -> list[WireEvent]:
    """Receive one frame and check the reference supervision was not called for it."""
    calls: list[object] = []
    real = sub.supervise_reference  # type: ignore[attr-defined]
    sub.supervise_reference = (  # type: ignore[attr-defined]
        lambda *a: calls.append(a) or real(*a))
    events = sub.receive(raw, 0.0)
    assert calls == []
    return events
