"""The cells of Tables IV and V, what the scheme should do in each, and their report."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml

from ied.fleet import paper_tables
from ied.fleet.paper_tables import Cell
from ied.grid.scenario import load_scenario
from ied.grid.topology import Grid, load_grid

REPO = Path(__file__).resolve().parents[2]
TIMES = yaml.safe_load((REPO / "configs" / "paper_tables.yaml").read_text())[
    "R12_operation_time_ms"]


@pytest.fixture(scope="module")
def grid() -> Grid:
    return load_grid(REPO / "configs" / "microgrid.yaml")


def test_both_tables_have_48_pole_pole_cells() -> None:
    cells = paper_tables.cells(["IV", "V"], TIMES["columns"], "pole-pole")
    assert len(cells) == 48 and len({c.slug for c in cells}) == 48


def test_the_neighbourhood_is_r12_and_the_lines_at_bus_2(grid: Grid) -> None:
    assert paper_tables.neighbourhood(grid) == [
        "R12", "R21", "R23", "R24", "R25", "R32", "R42", "R52"]


def test_table_iv_expects_the_faulted_lines_two_breakers(grid: Grid) -> None:
    cell = Cell("IV", "L24", "S3", "pole-pole")
    assert paper_tables.failed_relay(cell, grid) is None
    assert paper_tables.expected_breakers(cell, grid, ["R24", "R42", "R12"]) == {"R24", "R42"}


def test_table_v_expects_every_other_infeed_of_bus_2(grid: Grid) -> None:
    fleet = paper_tables.neighbourhood(grid)
    cell = Cell("V", "L23", "none", "pole-pole")
    assert paper_tables.failed_relay(cell, grid) == "R23"
    assert paper_tables.expected_breakers(cell, grid, fleet) == {"R12", "R32", "R42", "R52"}
    l12 = Cell("V", "L12", "none", "pole-pole")
    assert paper_tables.failed_relay(l12, grid) == "R21"
    assert paper_tables.expected_breakers(l12, grid, fleet) == {"R12", "R32", "R42", "R52"}


def test_a_cell_is_a_valid_scenario(grid: Grid, tmp_path: Path) -> None:
    cell = Cell("V", "L25", "S6", "pole-ground")
    path = tmp_path / "cell.yaml"
    path.write_text(yaml.safe_dump(paper_tables.scenario(cell, grid)))
    scenario = load_scenario(path, grid)
    assert scenario.silenced_relays == ("R25",)
    assert scenario.source_outages == ("S6",)
    assert "pole-ground" in scenario.name and "R25 silent" in scenario.name


def test_paper_values_come_from_the_right_cell() -> None:
    assert paper_tables.paper_values(Cell("IV", "L12", "S2", "pole-pole"), TIMES) == (
        0.58, 3.25)
    assert paper_tables.paper_values(Cell("V", "L24", "S8", "pole-pole"), TIMES) == (
        0.79, 34.35)
    assert paper_tables.paper_values(Cell("IV", "L23", "none", "pole-pole"), TIMES) == (
        None, None)
    assert paper_tables.paper_values(Cell("IV", "L12", "S2", "pole-ground"), TIMES) == (
        None, None)


def _result(**kw: Any) -> dict[str, Any]:
    base = {"breakers_open": ["R12", "R21"], "r12_ms": 12.0, "si_ms": 300.0}
    return {**base, **kw}


@pytest.mark.parametrize(("cell", "result", "expected", "paper", "ok"), [
    (Cell("IV", "L12", "none", "pole-pole"), _result(), {"R12", "R21"}, 0.51, True),
    (Cell("IV", "L12", "none", "pole-pole"), _result(si_ms=10.0), {"R12", "R21"}, 0.51, False),
    (Cell("IV", "L12", "none", "pole-pole"), _result(breakers_open=["R12", "R21", "R15"]),
     {"R12", "R21"}, 0.51, False),
    (Cell("IV", "L23", "none", "pole-pole"), _result(breakers_open=["R23", "R32"],
                                                     r12_ms=None), {"R23", "R32"}, None, True),
    (Cell("IV", "L23", "none", "pole-pole"), _result(breakers_open=["R23", "R32"]),
     {"R23", "R32"}, None, False),
    (Cell("V", "L23", "none", "pole-pole"), _result(breakers_open=["R12", "R32"]),
     {"R12", "R32", "R42", "R52"}, 0.69, True),
    (Cell("V", "L23", "none", "pole-pole"), _result(breakers_open=["R32"], r12_ms=None),
     {"R12", "R32", "R42", "R52"}, 0.69, False),
    (Cell("V", "L23", "none", "pole-pole"), _result(breakers_open=["R12", "R15"]),
     {"R12", "R32", "R42", "R52"}, 0.69, False),
    (Cell("V", "L12", "none", "pole-pole"), _result(r12_ms=None, breakers_open=["R32"]),
     {"R12", "R32", "R42", "R52"}, None, True),
])
def test_judge(cell: Cell, result: dict[str, Any], expected: set[str], paper: float | None,
               ok: bool) -> None:
    assert paper_tables.judge(cell, result, frozenset(expected), paper)[0] is ok


def test_the_report_lays_the_tables_out_as_the_paper() -> None:
    results = [{"table": "IV", "line": "L12", "outage": "none", "fault": "pole-pole",
                "r12_ms": 12.0, "si_ms": 310.5, "rule": 1, "paper_ms": 0.51,
                "paper_si_ms": 4.52, "trips": {"R12": 1, "R21": 1},
                "breakers_open": ["R12", "R21"], "expected_open": ["R12", "R21"],
                "cleared": True, "as_expected": True, "why": ""},
               {"table": "IV", "line": "L23", "outage": "none", "fault": "pole-pole",
                "r12_ms": 40.0, "si_ms": None, "rule": 2, "paper_ms": None,
                "paper_si_ms": None, "trips": {"R12": 2}, "breakers_open": ["R12"],
                "expected_open": ["R23", "R32"], "cleared": False, "as_expected": False,
                "why": "breakers other than the faulted line's two"}]
    text = paper_tables.report(results, ["none", "S1"], "the test fleet")
    assert "**1 of 2 cells as the scheme should behave.**" in text
    assert "| fault | none | S1 |" in text
    assert "| L12 | 12.00 (SI 310.50), rule 1 / paper 0.51 (SI 4.52) |  |" in text
    assert "| L23 | 40.00 (SI never), rule 2 / paper N/D **NO** |  |" in text
    assert "NO: breakers other than the faulted line's two" in text
