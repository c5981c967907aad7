"""The IDMT operate timer: integrates 1/t(I) while the current varies, as relays time a
changing fault current, and trips when the integral reaches 1.

Reset is definite-time (the t_reset of eq. (1)): when the current falls to or below pickup the
integral stops and is held; if the current stays below pickup for `reset_time`, the integral
and the operate output return to zero. If the current rises above pickup again before that,
timing resumes from the held value. Each current sample holds until the next one.
"""

from __future__ import annotations

from collections.abc import Iterable

from ied.protection.curves import IdmtCurve, validate_time_multiplier

_OPERATED = 1.0 - 1e-9  # absorbs rounding when the timer is polled exactly at its deadline


class OperateTimer:
    """Pure timer: `update(current, now)` with monotonic seconds; no clock of its own."""

    def __init__(
        self, curve: IdmtCurve, pickup: float, time_multiplier: float, reset_time: float
    ) -> None:
        if pickup <= 0:
            raise ValueError(f"pickup must be positive, got {pickup!r} A")
        if reset_time < 0:
            raise ValueError(f"reset time must not be negative, got {reset_time!r} s")
        self.curve = curve
        self.pickup = pickup
        self.time_multiplier = validate_time_multiplier(time_multiplier)
        self.reset_time = reset_time
        self._progress = 0.0
        self._current = 0.0
        self._last: float | None = None
        self._below_since: float | None = None

    @property
    def progress(self) -> float:
        """The integral of 1/t(I) so far, 0..1."""
        return self._progress

    @property
    def operated(self) -> bool:
        return self._progress >= _OPERATED

    def update(self, current: float, now: float) -> bool:
        """Take a current sample (A, in the operating direction) at `now`; True once operated."""
        self._advance(now)
        self._current = current
        if current > self.pickup:
            self._below_since = None
        elif self._below_since is None:
            self._below_since = now
        return self.operated

    def poll(self, now: float) -> bool:
        """Advance time with the last sample held; True once operated."""
        self._advance(now)
        return self.operated

    def next_deadline(self) -> float | None:
        """When the timer would next operate or reset if the current stays as it is."""
        if self._last is None:
            return None
        if self._current > self.pickup:
            if self.operated:
                return None
            remaining = (1.0 - self._progress) * self._time(self._current)
            return self._last + remaining
        if self._progress > 0.0 and self._below_since is not None:
            return self._below_since + self.reset_time
        return None

    def _time(self, current: float) -> float:
        return self.curve.operate_time(current, self.pickup, self.time_multiplier)

    def _advance(self, now: float) -> None:
        if self._last is not None and now < self._last:
            raise ValueError(f"time went backwards: {now!r} < {self._last!r}")
        if self._last is not None and self._current > self.pickup:
            increment = (now - self._last) / self._time(self._current)
            self._progress = min(1.0, self._progress + increment)
        elif self._below_since is not None and now >= self._below_since + self.reset_time:
            self._progress = 0.0
        self._last = now


def first_operate_time(timer: OperateTimer, samples: Iterable[tuple[float, float]]) -> float | None:
    """Exact operate time for a profile of (time, current) samples, each held until the next
    and the last held for ever; None if the timer never operates."""
    for now, current in samples:
        deadline = timer.next_deadline()
        if deadline is not None and deadline <= now and timer.poll(deadline):
            return deadline
        if timer.update(current, now):
            return now
    deadline = timer.next_deadline()
    if deadline is not None and timer.poll(deadline):
        return deadline
    return None
