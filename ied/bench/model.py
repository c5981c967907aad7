"""How fast the grid model steps, for pacing the grid publisher against the wall clock.

Kept out of ied.grid, which reads no clock; it uses only the clock it is given.
"""

from __future__ import annotations

import time
from collections.abc import Callable

from ied.grid.faults import Fault, FaultKind
from ied.grid.model import GridModel
from ied.grid.topology import Grid

# The costly case: a bolted fault, converters blocking, DC links freewheeling.
BENCH_FAULT = Fault(FaultKind.POLE_POLE, "L12", 50.0, 0.0)


def steps_per_second(grid: Grid, *, steps: int = 20000, fault: Fault | None = BENCH_FAULT,
                     clock: Callable[[], float] = time.perf_counter) -> float:
    """Model steps per second of `clock` time, from a steady start with `fault` applied.

    Real time needs at least `grid.model.steps_per_second`; the margin is what is left
    for the publisher's own work.
    """
    model = GridModel(grid)
    if fault is not None:
        model.apply_fault(fault)
    model.step()  # the faulted network is discretised before the clock starts
    start = clock()
    for _ in range(steps):
        model.step()
    return steps / (clock() - start)
