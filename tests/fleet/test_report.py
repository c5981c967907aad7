"""The report's verdict on a scenario's `expect`, from what the fleet did."""

from __future__ import annotations

from ied.fleet.report import expectation_lines
from ied.grid.scenario import Scenario

CASE = Scenario("L12", 0.25, expected_trips={"R12": 1, "R21": 1},
                expected_breakers=frozenset({"R12", "R21"}))


def test_a_run_that_did_what_the_scenario_expects_says_so() -> None:
    lines = expectation_lines(CASE, {"R12": 1, "R21": 1}, frozenset({"R12", "R21"}))
    assert "**As expected.**" in lines
    assert "| trips (relay: rule) | R12: 1, R21: 1 | R12: 1, R21: 1 | yes |" in lines


def test_an_extra_trip_or_breaker_is_not_as_expected() -> None:
    lines = expectation_lines(CASE, {"R12": 1, "R21": 1, "R15": 3},
                              frozenset({"R12", "R21", "R15"}))
    assert "**NOT as expected.**" in lines
    assert "| breakers open | R12, R21 | R12, R15, R21 | NO |" in lines


def test_a_scenario_without_expectations_adds_nothing() -> None:
    assert expectation_lines(Scenario("free", 0.1), {}, frozenset()) == []
