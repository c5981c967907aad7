from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml

from ied.config_paths import GRID_DESCRIPTION
from ied.grid.topology import Grid, GridConfigError, grid_from_mapping, load_grid

PAPER_TABLES = Path(__file__).resolve().parents[2] / "configs" / "paper_tables.yaml"


def _config() -> dict[str, Any]:
    return yaml.safe_load(GRID_DESCRIPTION.find().read_text())


def test_fourteen_buses_twenty_lines_forty_relays(grid: Grid) -> None:
    assert len(grid.buses) == 14
    assert len(grid.lines) == 20
    assert len(grid.relays) == 40
    assert len({r.name for r in grid.relays}) == 40


def test_relays_are_named_by_bus_and_ordered_per_line(grid: Grid) -> None:
    r12, r21 = grid.relays[0], grid.relays[1]
    assert (r12.name, r12.bus, r12.remote_bus, r12.line, r12.at_from_end) == \
        ("R12", "B1", "B2", "L12", True)
    assert (r21.name, r21.bus, r21.remote_bus, r21.at_from_end) == ("R21", "B2", "B1", False)
    for k, line in enumerate(grid.lines):
        assert grid.relays[2 * k].line == grid.relays[2 * k + 1].line == line.name
    assert grid.relay("R1011").bus == "B10"


def test_line_lengths_follow_table_one(grid: Grid) -> None:
    lines_km = yaml.safe_load(PAPER_TABLES.read_text())["grid"]["lines_km"]
    for length, names in lines_km.items():
        for name in names:
            assert grid.line(name).length_km == float(length)


def test_the_380_v_area_hangs_behind_the_dcdc_stage(grid: Grid) -> None:
    l47, l78, l79 = grid.line("L47"), grid.line("L78"), grid.line("L79")
    assert grid.line_terminal(l47, "B7") == "B7.hv"
    assert grid.line_terminal(l47, "B4") == "B4"
    assert grid.line_terminal(l79, "B7") == "B7.hv"
    assert grid.line_terminal(l78, "B7") == "B7"
    assert grid.terminal_voltage("B7.hv") == 1500.0
    assert grid.terminal_voltage("B7") == 380.0


def test_node_numbering_puts_buses_first(grid: Grid) -> None:
    assert grid.node_index("B1", "+") == 0
    assert grid.node_index("B1", "-") == 1
    assert grid.node_index("B14", "-") == 27
    assert grid.node_index("B7.hv", "+") == 28


def test_unknown_bus_in_a_line_is_named() -> None:
    data = _config()
    data["lines"]["L12"]["to"] = "B99"
    with pytest.raises(GridConfigError, match=r"L12.*B99"):
        grid_from_mapping(data)


def test_missing_model_section_is_a_config_error() -> None:
    data = _config()
    del data["model"]
    with pytest.raises(GridConfigError, match="model"):
        grid_from_mapping(data)


def test_step_longer_than_50_us_is_refused() -> None:
    data = _config()
    data["model"]["steps_per_second"] = 10000
    with pytest.raises(GridConfigError, match="50 us"):
        grid_from_mapping(data)


def test_voltage_mismatch_without_a_stage_is_refused() -> None:
    data = _config()
    data["dcdc_stages"] = {}
    with pytest.raises(GridConfigError, match="L47"):
        grid_from_mapping(data)


def test_unreadable_file_is_a_config_error(tmp_path: Path) -> None:
    with pytest.raises(GridConfigError, match="cannot read"):
        load_grid(tmp_path / "missing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("buses: [\n")
    with pytest.raises(GridConfigError, match="not valid YAML"):
        load_grid(bad)


def test_dcdc_low_side_must_match_its_bus() -> None:
    data = _config()
    data["dcdc_stages"]["DC7"]["low_side_v"] = 400
    with pytest.raises(GridConfigError, match="DC7"):
        grid_from_mapping(data)
