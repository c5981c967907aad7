"""Scenarios back to back: each cell on a whole second, a rest without a fault before it."""

from __future__ import annotations

import pytest

from ied.grid.programme import REST_S, Programme
from ied.grid.scenario import Scenario


def test_each_cell_starts_on_a_whole_second_at_least_the_rest_after_the_last_ended() -> None:
    cells = [Scenario("a", 0.25), Scenario("b", 1.0 - REST_S), Scenario("c", 0.9),
             Scenario("d", 0.5, silenced_relays=("R23",))]
    programme = Programme.back_to_back(cells)
    assert programme.starts == (0.0, 1.0, 2.0, 4.0)
    for k in range(1, len(cells)):
        assert programme.starts[k] - programme.end_s(k - 1) >= REST_S - 1e-9
    assert programme.duration_s == pytest.approx(4.5)
    assert programme.silenced_relays == {"R23"}


def test_a_programme_needs_a_scenario() -> None:
    with pytest.raises(ValueError, match="at least one"):
        Programme.back_to_back([])
