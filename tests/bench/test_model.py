from __future__ import annotations

import pytest

from ied.bench.model import run, steps_per_second
from ied.grid.topology import Grid, load_grid


@pytest.fixture(scope="module")
def grid() -> Grid:
    return load_grid()


def test_steps_per_second_divides_steps_by_clock_time(grid: Grid) -> None:
    ticks = iter([10.0, 10.5])
    rate = steps_per_second(grid, steps=100, clock=lambda: next(ticks))
    assert rate == pytest.approx(200.0)


def test_the_figure_compares_the_rate_with_real_time(grid: Grid) -> None:
    (figure,) = run(quick=True)
    assert figure.unit == "steps/s" and figure.reference_value == grid.model.steps_per_second
    assert figure.value is not None and figure.value > 0
    assert figure.ratio == pytest.approx(figure.value / grid.model.steps_per_second)
    assert figure.met == (figure.value >= grid.model.steps_per_second)
