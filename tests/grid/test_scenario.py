from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from ied.grid.faults import FaultKind
from ied.grid.scenario import ScenarioError, load_scenario, scenario_from_mapping
from ied.grid.topology import Grid

EXAMPLE: dict[str, Any] = {
    "name": "pole-pole fault on L23 at 50 %, S3 out, R23 silent",
    "duration_ms": 200,
    "fault": {"type": "pole_pole", "line": "L23", "position_pct": 50,
              "resistance_ohm": 0.01, "inception_ms": 20},
    "outages": {"lines": ["L15"], "sources": ["S3"]},
    "silenced_relays": ["R23"],
}


def test_the_issue_example_reads_as_data(grid: Grid) -> None:
    s = scenario_from_mapping(EXAMPLE, grid)
    assert s.duration_s == pytest.approx(0.2)
    assert s.fault is not None and s.fault.kind is FaultKind.POLE_POLE
    assert (s.fault.line, s.fault.position_pct, s.fault.resistance_ohm) == ("L23", 50.0, 0.01)
    assert s.fault_inception_s == pytest.approx(0.02)
    assert s.line_outages == ("L15",) and s.source_outages == ("S3",)
    assert s.silenced_relays == ("R23",)


def test_build_model_applies_outages_and_schedules_the_fault(grid: Grid) -> None:
    model = scenario_from_mapping(EXAMPLE, grid).build_model(grid)
    assert model.sources_in_service["S3"] is False
    assert not model.breaker_closed("R15") and not model.breaker_closed("R51")
    assert model.fault is None
    for _ in range(round(0.021 / model.dt)):
        model.step()
    assert model.fault is not None and model.fault.line == "L23"


def test_only_duration_is_required(grid: Grid) -> None:
    s = scenario_from_mapping({"duration_ms": 50}, grid, default_name="quiet")
    assert (s.name, s.fault, s.line_outages, s.silenced_relays) == ("quiet", None, (), ())


@pytest.mark.parametrize(("patch", "message"), [
    ({"duration_ms": 0}, "duration_ms: must be positive"),
    ({"duration_ms": "long"}, "duration_ms: expected a number"),
    ({"extra": 1}, "unknown key 'extra'"),
    ({"outages": {"lines": ["L99"]}}, "outages.lines: unknown name 'L99'"),
    ({"outages": {"sources": "S3"}}, "outages.sources: expected a list"),
    ({"silenced_relays": ["R99"]}, "silenced_relays: unknown name 'R99'"),
    ({"fault": {"type": "pole_pole"}}, "fault: line is required"),
    ({"fault": {"type": "arc", "line": "L12"}}, "fault type 'arc'"),
    ({"fault": {"type": "pole_pole", "line": "L12", "position_pct": 150}}, "position"),
    ({"fault": {"type": "pole_ground", "line": "L12", "pole": "x"}}, "pole"),
    ({"fault": {"type": "pole_pole", "line": "L12", "inception_ms": 500}}, "after the end"),
    ({"expect": {"trips": {"R99": 1}}}, "expect.trips: unknown key 'R99'"),
    ({"expect": {"trips": {"R12": 4}}}, "rule must be 1, 2 or 3"),
    ({"expect": {"breakers_open": ["R99"]}}, "expect.breakers_open: unknown name 'R99'"),
    ({"expect": {"tripped": []}}, "expect: unknown key 'tripped'"),
])
def test_bad_scenarios_say_what_is_wrong(grid: Grid, patch: dict[str, Any],
                                         message: str) -> None:
    with pytest.raises(ScenarioError, match=message):
        scenario_from_mapping({**EXAMPLE, **patch}, grid)


def test_load_scenario_from_yaml(grid: Grid, tmp_path: Path) -> None:
    path = tmp_path / "pg.yaml"
    path.write_text("duration_ms: 100\nfault: {type: pole_ground, line: L12, pole: '-'}\n")
    s = load_scenario(path, grid)
    assert s.name == "pg"
    assert s.fault is not None and s.fault.pole == "-"


def test_unreadable_or_malformed_scenario_files(grid: Grid, tmp_path: Path) -> None:
    with pytest.raises(ScenarioError, match="cannot read"):
        load_scenario(tmp_path / "none.yaml", grid)
    bad = tmp_path / "bad.yaml"
    bad.write_text("fault: [\n")
    with pytest.raises(ScenarioError, match="not valid YAML"):
        load_scenario(bad, grid)
    listed = tmp_path / "list.yaml"
    listed.write_text("- 1\n")
    with pytest.raises(ScenarioError, match="expected a mapping"):
        load_scenario(listed, grid)


def test_a_scenario_states_what_it_expects(grid: Grid) -> None:
    s = scenario_from_mapping({**EXAMPLE, "expect": {"trips": {"R32": 3, "R12": 3},
                                                     "breakers_open": ["R32", "R12"]}}, grid)
    assert s.expected_trips == {"R32": 3, "R12": 3}
    assert s.expected_breakers == frozenset({"R12", "R32"})
    quiet = scenario_from_mapping({**EXAMPLE, "expect": {"trips": {}, "breakers_open": []}},
                                  grid)
    assert quiet.expected_trips == {} and quiet.expected_breakers == frozenset()
    assert scenario_from_mapping(EXAMPLE, grid).expected_trips is None


def test_every_shipped_scenario_states_what_it_expects(grid: Grid) -> None:
    shipped = sorted((Path(__file__).resolve().parents[2] / "configs" / "scenarios")
                     .glob("*.yaml"))
    assert shipped
    for path in shipped:
        s = load_scenario(path, grid)
        assert s.expected_trips is not None and s.expected_breakers is not None, path.name
