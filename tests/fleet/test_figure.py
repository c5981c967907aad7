"""The report's figure: the IDMT comparison on a current profile, and the drawing itself."""

from __future__ import annotations

from pathlib import Path

import pytest

from ied.fleet.figure import Panel, draw, idmt_trip_ms
from ied.protection.curves import curve

SI = "standard inverse/IEC"


def test_idmt_trip_on_a_constant_current_is_eq_2() -> None:
    samples = [(float(t), 2000.0) for t in range(0, 50)]
    expected = curve(SI).operate_time(2000.0, 500.0, 0.025) * 1000
    assert idmt_trip_ms(samples, 500.0, 0.025, SI, None) == pytest.approx(expected, abs=1.0)


def test_idmt_holds_the_current_at_the_breaker_opening() -> None:
    """After the opening the capture shows 0 A; the IDMT relay is judged as if the fault had
    gone on at the last current before it."""
    cleared = [(float(t), 2000.0 if t <= 24 else 0.0) for t in range(0, 100)]
    held = idmt_trip_ms(cleared, 500.0, 0.025, SI, until_ms=24.0)
    assert held is not None and held > 24.0
    assert idmt_trip_ms(cleared, 500.0, 0.025, SI, None) is None  # 0 A never trips
    assert idmt_trip_ms([(1.0, 100.0)], 500.0, 0.025, SI, None) is None


def test_a_figure_is_drawn_with_every_instant(tmp_path: Path) -> None:
    pytest.importorskip("matplotlib")
    panel = Panel("R12", [(float(t), 1000.0 if 0 <= t < 36 else 0.0) for t in range(-20, 80)],
                  845.5, [("R12 pickup", 12.0), ("neighbour R21 pickup GOOSE", 1.0),
                          ("R12 trip GOOSE", 12.0), ("R12 breaker open", 36.0)], 95.0, 119.0)
    png, svg = tmp_path / "f.png", tmp_path / "f.svg"
    assert draw([panel], "L12", png, svg)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    text = svg.read_text()
    for label in ("R12 current (SV)", "pickup 845.5 A", "neighbour R21 pickup GOOSE: 1.0 ms",
                  "R12 breaker open: 36.0 ms", "IDMT trip: 95.0 ms", "IDMT breaker open"):
        assert label in text, label


def test_the_active_pickup_follows_the_relays_group_changes(tmp_path: Path) -> None:
    pytest.importorskip("matplotlib")
    panel = Panel("R12", [(float(t), 100.0) for t in range(-20, 80)], 62.32, (), None, None,
                  [(-20.0, 62.32), (49.0, 106.7)])
    png, svg = tmp_path / "f.png", tmp_path / "f.svg"
    assert draw([panel], "L25", png, svg)
    text = svg.read_text()
    assert "active pickup: 62.32 A -&gt; 106.7 A" in text  # the SVG escapes ">"
    assert "pickup 62.32 A" not in text  # one line that moves, not a fixed one


def test_an_instant_after_the_captured_current_is_named_but_not_drawn(tmp_path: Path) -> None:
    pytest.importorskip("matplotlib")
    currents = [(float(t), 900.0 if t >= 0 else 50.0) for t in range(-100, 400)]
    late = Panel("R12", currents, 952.14, [("R12 trip GOOSE", 163.0)], 2942.9, 2966.9)
    png, svg = tmp_path / "late.png", tmp_path / "late.svg"
    assert draw([late], "L23", png, svg)
    text = svg.read_text()
    assert "IDMT trip: 2942.9 ms (after the plot)" in text
    assert "R12 trip GOOSE: 163.0 ms" in text and "163.0 ms (after" not in text
