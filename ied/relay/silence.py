"""Windows of model time in which a relay is failed silent (Table V: the adjacent relay fails).

While its sample clock is inside one, nothing leaves the relay: no status GOOSE, no
retransmission, no decision in its log. Its machine runs on, so it leaves the window
knowing the grid's condition, and publishes its state at the first sample after the window.
A programme of scenarios (ied.grid.programme) silences a relay for the cells that fail it,
from the cell's start to the next cell's, so the fleet runs each such cell without it and
hears it again in the cells after, on one start.
"""

from __future__ import annotations

from dataclasses import dataclass

from ied.protection.machine import SAME_INSTANT_S


@dataclass(frozen=True, slots=True)
class SilentWindow:
    start_s: float
    end_s: float | None = None  # None: to the end of the run

    def __post_init__(self) -> None:
        if self.start_s < 0 or (self.end_s is not None and self.end_s <= self.start_s):
            raise ValueError(f"silent window {self.text()}: needs 0 <= start < end")

    def covers(self, time_s: float) -> bool:
        return (time_s >= self.start_s - SAME_INSTANT_S
                and (self.end_s is None or time_s < self.end_s - SAME_INSTANT_S))

    def text(self) -> str:
        """START:END in model seconds (END left out: to the end), as `ied relay --silent`
        takes it."""
        return f"{self.start_s:g}:" + ("" if self.end_s is None else f"{self.end_s:g}")

    @classmethod
    def parse(cls, text: str) -> SilentWindow:
        start, sep, end = text.partition(":")
        try:
            if not sep:
                raise ValueError
            return cls(float(start), float(end) if end.strip() else None)
        except ValueError as exc:
            detail = f": {exc}" if str(exc) else ""
            raise ValueError(f"{text!r}: expected START:END or START: in model seconds"
                             f"{detail}") from None
