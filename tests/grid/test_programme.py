"""Scenarios back to back: each cell on a whole second, a rest without a fault before it,
and a cell's failed relays silent from its start to the next cell's."""

from __future__ import annotations

import pytest

from ied.grid.programme import REST_S, Programme
from ied.grid.scenario import Scenario
from ied.relay.silence import SilentWindow


def test_each_cell_starts_on_a_whole_second_at_least_the_rest_after_the_last_ended() -> None:
    cells = [Scenario("a", 0.25), Scenario("b", 1.0 - REST_S), Scenario("c", 0.9),
             Scenario("d", 0.5, silenced_relays=("R23",))]
    programme = Programme.back_to_back(cells)
    assert programme.starts == (0.0, 1.0, 2.0, 4.0)
    for k in range(1, len(cells)):
        assert programme.starts[k] - programme.end_s(k - 1) >= REST_S - 1e-9
    assert programme.duration_s == pytest.approx(4.5)


def test_a_relay_is_silent_from_its_cells_start_to_the_next_cells() -> None:
    cells = [Scenario("a", 0.25, silenced_relays=("R23",)), Scenario("b", 0.25),
             Scenario("c", 0.25, silenced_relays=("R23", "R24")),
             Scenario("d", 0.25, silenced_relays=("R23",))]
    programme = Programme.back_to_back(cells)
    assert programme.silent_windows("R23") == (SilentWindow(0.0, 1.0), SilentWindow(2.0))
    assert programme.silent_windows("R24") == (SilentWindow(2.0, 3.0),)
    assert programme.silent_windows("R12") == ()
    assert programme.silenced_relays == frozenset()  # R23 speaks in cell b
    alone = Programme.back_to_back([cells[2]])
    assert alone.silenced_relays == {"R23", "R24"}  # silent throughout: need not run


def test_a_programme_needs_a_scenario() -> None:
    with pytest.raises(ValueError, match="at least one"):
        Programme.back_to_back([])
