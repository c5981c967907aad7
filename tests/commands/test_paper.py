"""`ied paper` live: one cell per row of Tables IV and V on R12's neighbourhood, back to
back on one fleet started once (Table V's failed relays silent in their cells), and
`--selectivity` on the whole fleet for the line whose far end cannot see its zone-end fault
(R126 is blind there: R612 and R126 must still clear L612 alone)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


@pytest.mark.netns
def test_l612_is_cleared_by_exactly_its_own_breakers(lab_tools: None, tmp_path: Path) -> None:
    done = subprocess.run(
        [sys.executable, "-m", "ied", "paper", "--selectivity", "--lines", "L612",
         "--out", str(tmp_path)],
        cwd=REPO, capture_output=True, text=True, timeout=600, check=False)
    assert done.returncode == 0, done.stdout + done.stderr
    (result,) = json.loads((tmp_path / "results.json").read_text())
    assert result["line"] == "L612" and result["selective"] and result["cleared"]
    assert result["breakers_open"] == ["R126", "R612"]
    assert set(result["trips"]) == {"R126", "R612"}
    assert "1 of 1 lines cleared" in (tmp_path / "report.md").read_text()
    assert (tmp_path / "L612" / "capture.pcap").stat().st_size > 0


@pytest.mark.netns
def test_one_cell_per_row_of_both_tables(lab_tools: None, tmp_path: Path) -> None:
    """CI's subset of `ied paper`: the no-outage column, both tables, all four rows."""
    done = subprocess.run(
        [sys.executable, "-m", "ied", "paper", "--columns", "none", "--out", str(tmp_path)],
        cwd=REPO, capture_output=True, text=True, timeout=900, check=False)
    assert done.returncode == 0, done.stdout + done.stderr[-4000:]
    results = json.loads((tmp_path / "results.json").read_text())
    assert [(r["table"], r["line"]) for r in results] == [
        (t, line) for t in ("IV", "V") for line in ("L12", "L23", "L24", "L25")]
    for r in results:
        assert r["as_expected"], r
        assert set(r["breakers_open"]) <= set(r["expected_open"])
        if r["table"] == "IV":
            assert r["breakers_open"] == r["expected_open"]
            assert (r["r12_ms"] is not None) is (r["line"] == "L12")
        if r["paper_ms"] is not None:  # timed: faster than standard inverse, or SI never
            assert r["r12_ms"] is not None
            assert r["si_ms"] is None or r["r12_ms"] < r["si_ms"]
    text = (tmp_path / "report.md").read_text()
    assert "## Table IV" in text and "## Table V" in text
    assert "paper 0.51 (SI 4.52)" in text  # the paper's L12 / no-outage cell beside ours
    cell = tmp_path / "V-L23-none-pole-pole"
    assert (cell / "capture.pcap").stat().st_size > 0
    assert (cell / "currents.png").stat().st_size > 0
    # all eight cells back to back on one fleet started once
    assert [p.name for p in (tmp_path / "runs").iterdir()] == ["tables"]
    logs = tmp_path / "runs" / "tables" / "logs"
    records = [json.loads(line) for line in (logs / "GRID.jsonl").read_text().splitlines()]
    starts = [r["model_time_s"] for r in records if r.get("event") == "cell started"]
    assert [r["cell"] for r in records if r.get("event") == "cell started"] == list(range(8))
    # each Table V cell's failed relay silent in its cell only, and heard in the next
    for k, r in enumerate(results):
        if r["table"] != "V":
            continue
        failed = r["failed_relay"]
        assert failed not in r["trips"] and failed not in r["breakers_open"]
        edges = [(x["event"], x["time"]) for x in map(json.loads, (
            logs / f"{failed}.jsonl").read_text().splitlines())
            if x.get("event") in ("relay silent", "relay speaking")]
        assert ("relay silent", pytest.approx(starts[k])) in edges
        if k + 1 < len(starts):
            assert ("relay speaking", pytest.approx(starts[k + 1])) in edges

def test_bad_columns_are_bad_input() -> None:
    done = subprocess.run([sys.executable, "-m", "ied", "paper", "--columns", "S9"],
                          cwd=REPO, capture_output=True, text=True, timeout=60, check=False)
    assert done.returncode == 2
    assert "unknown columns: S9" in done.stderr and "Traceback" not in done.stderr


def test_an_unknown_line_is_bad_input() -> None:
    done = subprocess.run([sys.executable, "-m", "ied", "paper", "--selectivity",
                           "--lines", "L99"], cwd=REPO, capture_output=True, text=True,
                          timeout=60, check=False)
    assert done.returncode == 2 and "unknown lines: L99" in done.stderr
