"""Scenarios run back to back on one fleet, as a test set replays its cases on one relay.

Each scenario (a cell of the programme) begins from the grid's steady state under its own
outages, every other breaker closed, on a whole second of model time and at least `REST_S`
after the one before it ended. Between two, the fault is gone: a tripped relay releases its
trip (the seal-in is 50 ms), a picked-up one resets, and a breaker still opening opens,
before the next cell's pre-fault state is loaded. A whole second, because the merging
units' smpCnt wraps each second: a cell's capture, cut at its start, counts its own model
time from 0, as a capture of that scenario alone would.

A relay a cell silences (Table V's failed relay) is failed silent from that cell's start to
the next cell's (`silent_windows`, ied.relay.silence): the fleet runs it throughout, and the
cells after hear it again. One that every cell silences need not run at all.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from ied.grid.scenario import Scenario
from ied.protection.machine import SAME_INSTANT_S
from ied.relay.silence import SilentWindow

REST_S = 0.2  # model seconds without a fault between one cell's end and the next one's start


@dataclass(frozen=True, slots=True)
class Programme:
    cells: tuple[Scenario, ...]
    starts: tuple[float, ...]   # model time each cell begins at

    @classmethod
    def back_to_back(cls, scenarios: Sequence[Scenario]) -> Programme:
        if not scenarios:
            raise ValueError("a programme needs at least one scenario")
        starts = [0.0]
        for scenario in scenarios[:-1]:
            earliest = starts[-1] + scenario.duration_s + REST_S
            starts.append(float(math.ceil(earliest - SAME_INSTANT_S)))
        return cls(tuple(scenarios), tuple(starts))

    def end_s(self, cell: int) -> float:
        return self.starts[cell] + self.cells[cell].duration_s

    @property
    def duration_s(self) -> float:
        return self.end_s(len(self.cells) - 1)

    @property
    def silenced_relays(self) -> frozenset[str]:
        """Relays silent in every cell: the fleet leaves them out, the grid ignores them."""
        return frozenset.intersection(*(frozenset(c.silenced_relays) for c in self.cells))

    def silent_windows(self, relay: str) -> tuple[SilentWindow, ...]:
        """When `relay` is failed silent: from the start of each cell that silences it to
        the next cell's start (to the end after the last), cells in a row joined."""
        windows: list[SilentWindow] = []
        for k, cell in enumerate(self.cells):
            if relay not in cell.silenced_relays:
                continue
            end = self.starts[k + 1] if k + 1 < len(self.cells) else None
            if windows and windows[-1].end_s == self.starts[k]:
                windows[-1] = SilentWindow(windows[-1].start_s, end)
            else:
                windows.append(SilentWindow(self.starts[k], end))
        return tuple(windows)
