from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from ied.grid.contingency import (
    NONE,
    breaking_time_s,
    fault_current_tables,
    format_comparison,
    paper_table,
    peak_forward_currents,
    remote_lines,
    zone_end_fault,
)
from ied.grid.faults import FaultKind
from ied.grid.model import GridModel, GridModelError
from ied.grid.topology import Grid

PAPER_TABLES = Path(__file__).resolve().parents[2] / "configs" / "paper_tables.yaml"


def test_zone_end_is_the_far_end_of_the_relays_line(grid: Grid) -> None:
    r12, r21 = zone_end_fault(grid, "R12"), zone_end_fault(grid, "R21")
    assert (r12.line, r12.position_pct) == ("L12", 100.0)
    assert (r21.line, r21.position_pct) == ("L12", 0.0)


def test_window_is_the_breaking_time_of_equation_one(grid: Grid) -> None:
    assert breaking_time_s(grid) == pytest.approx(0.024)


def test_batched_what_if_matches_a_single_run(grid: Grid) -> None:
    relays = ["R12", "R21", "R47", "R87"]
    faults = [zone_end_fault(grid, r) for r in relays]
    batch = peak_forward_currents(GridModel(grid), faults, relays, 0.01)
    for relay, fault, peak in zip(relays, faults, batch, strict=True):
        model = GridModel(grid)
        model.apply_fault(fault)
        k = model.relay_names.index(relay)
        single = max(model.step().relay_currents[k].max() for _ in range(round(0.01 / model.dt)))
        assert peak == pytest.approx(single, rel=1e-9)


def test_what_if_faults_must_share_a_network_size(grid: Grid) -> None:
    model = GridModel(grid, line_outages=["L23"])
    faults = [zone_end_fault(grid, "R12"), zone_end_fault(grid, "R23")]
    with pytest.raises(GridModelError, match="conduct"):
        model.what_if(faults, ["R12", "R23"])


@pytest.fixture(scope="module")
def r12_table(grid: Grid):  # type: ignore[no-untyped-def]
    return fault_current_tables(grid, ["R12", "R21"], rows=[NONE, "L12", "L15", "L25"],
                                columns=[NONE, "S1", "S2"])


def test_table_has_table_three_shape(r12_table) -> None:  # type: ignore[no-untyped-def]
    table = r12_table["R12"]
    assert table.rows == (NONE, "L12", "L15", "L25")
    assert table.columns == (NONE, "S1", "S2")
    assert table.values.shape == (4, 3)


def test_own_line_out_is_not_defined(r12_table) -> None:  # type: ignore[no-untyped-def]
    for relay in ("R12", "R21"):
        assert all(r12_table[relay].value("L12", c) is None for c in (NONE, "S1", "S2"))
        assert r12_table[relay].value(NONE, NONE) is not None


def test_fault_currents_exceed_the_load_currents(grid: Grid,
                                                 r12_table) -> None:  # type: ignore[no-untyped-def]
    load = abs(GridModel(grid).sample().relay_current[0])
    assert r12_table["R12"].value(NONE, NONE) > 5 * load


def test_table_keeps_the_prefault_load_current(grid: Grid,
                                               r12_table) -> None:  # type: ignore[no-untyped-def]
    table = r12_table["R21"]
    model = GridModel(grid, line_outages=["L25"], source_outages=["S2"])
    expected = model.sample().relay_currents[model.relay_names.index("R21")].max()
    assert table.load_a[table.rows.index("L25"), table.columns.index("S2")] == \
        pytest.approx(expected)
    assert np.isnan(table.load_a[table.rows.index("L12")]).all()


def test_losing_the_slack_behind_r12_lowers_its_fault_current(
        r12_table) -> None:  # type: ignore[no-untyped-def]
    table = r12_table["R12"]
    assert table.value(NONE, "S1") < 0.5 * table.value(NONE, NONE)
    assert table.minimum() == pytest.approx(np.nanmin(table.values))


def test_fault_resistance_lowers_the_minimum_fault_current(grid: Grid) -> None:
    kwargs = {"rows": [NONE], "columns": [NONE], "window_s": 0.01}
    bolted = fault_current_tables(grid, ["R23"], **kwargs)["R23"].value(NONE, NONE)
    resistive = fault_current_tables(grid, ["R23"], resistance_ohm=2.0, **kwargs)["R23"]
    assert resistive.value(NONE, NONE) < bolted


def test_pole_ground_sweep_runs(grid: Grid) -> None:
    table = fault_current_tables(grid, ["R12"], kind=FaultKind.POLE_GROUND, rows=[NONE],
                                 columns=[NONE], window_s=0.005)["R12"]
    assert table.value(NONE, NONE) > 0


def test_map_fn_spreads_the_conditions(grid: Grid, r12_table) -> None:  # type: ignore[no-untyped-def]
    calls: list[object] = []

    def counting_map(fn, tasks):  # type: ignore[no-untyped-def]
        for task in tasks:
            calls.append(task)
            yield fn(task)

    again = fault_current_tables(grid, ["R12", "R21"], rows=[NONE, "L12", "L15", "L25"],
                                 columns=[NONE, "S1", "S2"], map_fn=counting_map)
    assert len(calls) == 12 + len(grid.lines) * 3  # conditions, then one clearing per line
    assert np.array_equal(again["R12"].values, r12_table["R12"].values, equal_nan=True)


def test_after_a_clearing_s1_carries_the_load_of_the_blocked_pv(
        r12_table) -> None:  # type: ignore[no-untyped-def]
    """R12 after L15 was cleared: S1's output has only L12 left, while the PV converters
    ride out their undervoltage block; far above its steady share, still below the fault."""
    table = r12_table["R12"]
    at = table.rows.index("L15"), table.columns.index(NONE)
    assert table.recovery_a[at] > 3 * table.load_a[at]
    assert table.recovery_a[at] < table.values[at]
    assert np.isnan(table.recovery_a[table.rows.index(NONE)]).all()


def test_remote_fault_currents_fill_the_no_outage_row_only(
        grid: Grid, r12_table) -> None:  # type: ignore[no-untyped-def]
    table = r12_table["R12"]
    none_row = table.rows.index(NONE)
    assert np.isfinite(table.through_a[none_row]).all()
    assert table.through_a[none_row, 0] < table.values[none_row, 0]
    assert np.isnan(np.delete(table.through_a, none_row, axis=0)).all()
    assert "L23" not in remote_lines(grid, "R12") and "L12" not in remote_lines(grid, "R12")
    assert "L34" in remote_lines(grid, "R12")


def test_comparison_with_the_paper_prints_both(r12_table) -> None:  # type: ignore[no-untyped-def]
    paper = paper_table(yaml.safe_load(PAPER_TABLES.read_text()))
    assert paper.value("L15", NONE) == pytest.approx(840.3)
    assert paper.value("L12", "S1") is None
    text = format_comparison(r12_table["R12"], paper)
    lines = text.splitlines()
    assert lines[0].startswith("R12 minimum fault current")
    assert any(line.startswith("L15") and "/ 840" in line for line in lines)
    assert any(line.startswith("L12") and "N/D / N/D" in line for line in lines)
    assert "model / paper: median" in text
