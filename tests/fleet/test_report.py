"""The report's verdict on a scenario's `expect`, from what the fleet did, its list of the
relays that died while the grid ran, and the figure's view of a relay."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import yaml

from ied.fleet.report import (
    WireView,
    expectation_lines,
    figure_panels,
    late_line,
    restart_lines,
)
from ied.fleet.supervisor import Restart
from ied.grid.scenario import Scenario
from ied.protection.groups import SettingGroups
from ied.runtime.log_events import RELAY_RUNNING, RELAY_STOPPED

SETTINGS = Path(__file__).resolve().parents[2] / "configs" / "settings.yaml"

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


def test_the_relays_that_died_are_listed_with_what_the_supervisor_did() -> None:
    died = [Restart("R21", 0.052, -9, True, 1, True, 2.352),
            Restart("R33", 2.5, 1, False, 4, False, None)]
    lines = restart_lines(died, 2.151, [("R21", 0.04), ("R21", 2.4)])
    assert ("| R21 | SIGKILL (--kill) | 52.0 ms (-2099.0) | 2352.0 ms (+201.0) "
            "| 2400.0 ms (+249.0) | 1 |") in lines  # the grid's pacing after the restart
    assert "| R33 | exit 1 | 2500.0 ms (+349.0) | no: it stays down | - | 4 |" in lines
    assert "Restarts: R21 1x" in lines
    assert restart_lines([], 2.151) == []


def test_a_life_paced_again_is_the_one_after_its_start_and_before_its_next_death() -> None:
    died = [Restart("R21", 0.1, -9, True, 1, True, 0.1),
            Restart("R21", 0.3, -9, True, 2, True, 0.35)]
    lines = restart_lines(died, None, [("R21", 0.4)])
    assert "| R21 | SIGKILL (--kill) | 100.0 ms | 100.0 ms | - | 1 |" in lines  # died unpaced
    assert "| R21 | SIGKILL (--kill) | 300.0 ms | 350.0 ms | 400.0 ms | 2 |" in lines


def test_the_figures_pickup_follows_the_group_over_the_captured_current_only() -> None:
    """The group at the capture's first sample (a change before it counts), then each
    change inside the capture; one after the capture's end is not drawn."""
    groups = {"R12": SettingGroups.from_dict(yaml.safe_load(SETTINGS.read_text())["relays"]["R12"])}
    log = [{"event": RELAY_RUNNING, "group": 2, "neighbours": []},
           {"decision": "GroupChange", "time": 0.0, "group": 5},     # before the capture
           {"decision": "GroupChange", "time": 0.149, "group": 4},   # inside it
           {"decision": "GroupChange", "time": 0.9, "group": 1}]     # after its end
    view = WireView(Counter(), 0, {"R12": [(t / 1000, 10.0) for t in range(50, 400)]}, {}, {})
    (panel,) = figure_panels({"R12": log, "GRID": []}, "GRID", view, ["R12"], groups, t0=0.1)
    strval = groups["R12"].group
    assert [(round(t, 6), a) for t, a in panel.active_pickups] == [
        (-50.0, strval(5).pickup_a), (49.0, strval(4).pickup_a)]


def test_the_report_names_the_relays_that_took_a_neighbour_status_late() -> None:
    on_time = {"R12": [{"event": RELAY_STOPPED, "neighbour_statuses_late": 0}], "GRID": []}
    assert "every one taken at its sample" in late_line(on_time)
    late = {**on_time, "R21": [{"event": RELAY_STOPPED, "neighbour_statuses_late": 2}]}
    assert "taken late, at the next sample: R21 2" in late_line(late)
    restarted = {**on_time, "R21": [{"event": RELAY_STOPPED, "neighbour_statuses_late": 2},
                                    {"event": RELAY_STOPPED, "neighbour_statuses_late": 3}]}
    assert "taken late, at the next sample: R21 5" in late_line(restarted)
