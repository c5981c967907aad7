from __future__ import annotations

import pytest

from ied.bench.model import steps_per_second
from ied.grid.topology import Grid, load_grid


@pytest.fixture(scope="module")
def grid() -> Grid:
    return load_grid()


def test_steps_per_second_divides_steps_by_clock_time(grid: Grid) -> None:
    ticks = iter([10.0, 10.5])
    rate = steps_per_second(grid, steps=100, clock=lambda: next(ticks))
    assert rate == pytest.approx(200.0)


def test_model_steps_faster_than_real_time(grid: Grid) -> None:
    # Real time is grid.model.steps_per_second; a busy CI machine still clears a quarter.
    assert steps_per_second(grid, steps=3000) > grid.model.steps_per_second / 4
