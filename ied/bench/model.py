"""How fast the grid model steps against real time: the grid publisher must step the network
at least `steps_per_second` times per wall-clock second to keep pace.

Kept out of ied.grid, which reads no clock; it uses only the clock it is given.
"""

from __future__ import annotations

import time
from collections.abc import Callable

from ied.bench.figures import Figure
from ied.grid.faults import Fault, FaultKind
from ied.grid.model import GridModel
from ied.grid.topology import Grid, load_grid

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


def run(quick: bool) -> list[Figure]:
    """Steps per second of the faulted model against the real-time rate of the configured
    grid; the publisher's own work (SV encoding, sending) needs the margin above 1x."""
    grid = load_grid()
    real_time = grid.model.steps_per_second
    rate = steps_per_second(grid, steps=2000 if quick else 20000)
    return [Figure(
        name="grid model steps, L12 pole-pole fault", value=rate, unit="steps/s",
        reference="real time (configs/microgrid.yaml steps_per_second)",
        reference_value=real_time, ratio=rate / real_time, target=">= 1x real time",
        met=rate >= real_time,
        detail=f"GridModel.step() from a steady start with {BENCH_FAULT.kind.value} on "
               f"{BENCH_FAULT.line}, control law every {grid.model.control_steps} steps")]
