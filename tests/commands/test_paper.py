"""`ied paper --selectivity` on the whole fleet, for the line whose far end cannot see its
zone-end fault (R126 is blind there: R612 and R126 must still clear L612 alone)."""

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


def test_the_tables_replay_is_refused_with_a_reason() -> None:
    done = subprocess.run([sys.executable, "-m", "ied", "paper"], cwd=REPO,
                          capture_output=True, text=True, timeout=60, check=False)
    assert done.returncode == 2
    assert "only --selectivity is built so far" in done.stderr
    assert "Traceback" not in done.stderr


def test_an_unknown_line_is_bad_input() -> None:
    done = subprocess.run([sys.executable, "-m", "ied", "paper", "--selectivity",
                           "--lines", "L99"], cwd=REPO, capture_output=True, text=True,
                          timeout=60, check=False)
    assert done.returncode == 2 and "unknown lines: L99" in done.stderr
