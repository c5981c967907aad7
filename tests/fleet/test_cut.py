"""A programme's run cut into its cells: logs by model time (or wall time where a record has
none), shifted to the cell's start, the grid's own start and stop per cell, the group a
relay held when the cell began; and the capture cut so each cell reads its own model time."""

from __future__ import annotations

from pathlib import Path

import pytest

from ied.fleet.cut import cut_capture, cut_logs
from ied.fleet.lab import LabError
from ied.fleet.report import wire_view
from ied.grid.programme import Programme
from ied.grid.scenario import Scenario
from ied.grid.topology import load_grid
from ied.link.pcap import PcapWriter
from ied.runtime.log_events import (
    CELL_ENDED,
    CELL_STARTED,
    GRID_RUNNING,
    GRID_STOPPED,
    RELAY_RUNNING,
)
from ied.scl.loader import load
from ied.simulator.node import GridNode
from ied.simulator.wiring import grid_wiring
from tests.relay.peers import PROTECTION, REPO, SCD


def _stamp(second: int) -> str:
    return f"2026-12-22T03:00:{second:02d}.000000Z"


def _cell(k: int, start: float, wall: int, outage: str | None) -> list[dict[str, object]]:
    return [
        {"event": CELL_STARTED, "timestamp": _stamp(wall), "model_time_s": start, "cell": k,
         "scenario": f"cell {k}", "line_outages": [], "source_outages": [outage] if outage
         else [], "fault": "pole-pole fault on L12", "fault_inception_s": start + 0.1},
        {"event": "fault inception", "timestamp": _stamp(wall), "model_time_s": start + 0.101},
        {"event": CELL_ENDED, "timestamp": _stamp(wall + 1), "model_time_s": start + 0.25,
         "cell": k, "scenario": f"cell {k}", "breakers_open": ["R12"], "wall_time_s": 0.5},
    ]


def test_each_cells_logs_are_its_stretch_of_the_run_from_its_own_start() -> None:
    """Cell 0 runs 0-0.25 s (wall :01-:02), cell 1 1.0-1.25 s (:03-:04); a rest between."""
    grid = [{"event": GRID_RUNNING, "timestamp": _stamp(0), "rate": 1000},
            *_cell(0, 0.0, 1, None), *_cell(1, 1.0, 3, "S1"),
            {"event": GRID_STOPPED, "timestamp": _stamp(5), "model_time_s": 1.25}]
    relay = [{"event": RELAY_RUNNING, "timestamp": _stamp(0), "group": 1},
             {"event": "decision", "decision": "Pickup", "time": 0.111, "timestamp": _stamp(1)},
             {"event": "decision", "decision": "Drop", "time": 0.6, "timestamp": _stamp(2)},
             {"event": "supervision", "kind": "stale",  # in the rest
              "timestamp": "2026-12-22T03:00:02.500000Z"},
             {"event": "decision", "decision": "GroupChange", "time": 1.0, "group": 3,
              "timestamp": _stamp(3)},
             {"event": "supervision", "kind": "rejected", "timestamp": _stamp(4)},
             {"event": "decision", "decision": "TripDelayed", "time": 1.12, "deadline": 1.15,
              "timestamp": _stamp(4)}]
    first, second = cut_logs({"GRID": grid, "R12": relay}, "GRID")
    assert [r.get("decision", r["event"]) for r in first["R12"]] == [RELAY_RUNNING, "Pickup"]
    assert [r.get("decision", r["event"]) for r in second["R12"]] == [
        RELAY_RUNNING, "GroupChange", "supervision", "TripDelayed"]
    delayed = second["R12"][-1]
    assert (delayed["time"], delayed["deadline"]) == pytest.approx((0.12, 0.15))
    assert second["R12"][0]["group"] == 1  # its change came after the cell's start
    running, inception, stopped = second["GRID"]
    assert running["event"] == GRID_RUNNING and running["rate"] == 1000
    assert running["outages"] == {"lines": [], "sources": ["S1"]}
    assert running["fault_inception_s"] == pytest.approx(0.1)
    assert inception["model_time_s"] == pytest.approx(0.101)
    assert stopped["event"] == GRID_STOPPED and stopped["breakers_open"] == ["R12"]
    assert stopped["model_time_s"] == pytest.approx(0.25) and stopped["real_time_factor"] == 0.5


def test_a_programme_that_did_not_end_is_a_clear_error() -> None:
    grid = [{"event": GRID_RUNNING, "timestamp": _stamp(0)}, *_cell(0, 0.0, 1, None)[:2]]
    with pytest.raises(LabError, match="1 cell starts and 0 cell ends"):
        cut_logs({"GRID": grid}, "GRID")


def test_each_cells_capture_counts_its_model_time_from_its_start(tmp_path: Path) -> None:
    grid = load_grid(REPO / "configs" / "microgrid.yaml")
    programme = Programme.back_to_back([Scenario("a", 0.03),
                                        Scenario("b", 0.02, source_outages=("S1",))])
    wiring = grid_wiring(load(SCD), "GRID")
    node = GridNode(wiring, programme.cells[0].build_model(grid), bytes.fromhex("020000000001"),
                    sample_rate=1000, clearing=PROTECTION.coordination.clearing, start=0.0,
                    merging_units=frozenset({"MU1"}), programme=programme)
    whole = tmp_path / "whole.pcap"
    with PcapWriter(whole) as writer:
        for frame in node.start(0.0, 1.7e9).frames:
            writer.write(frame, 1.7e9)
        while node.model.time_s < programme.duration_s - 1e-9:
            for frame in node.sample(node.next_sample(), 1.7e9).frames:
                writer.write(frame, 1.7e9)
    parts = [tmp_path / "a.pcap", tmp_path / "b.pcap"]
    windows = [(start, programme.end_s(k)) for k, start in enumerate(programme.starts)]
    counts = cut_capture(whole, windows, parts)
    # cell a: its start-up condition and its 30 samples (the rest after it goes to none);
    # cell b: the condition published at its start and its 20 samples
    assert counts == [1 + 30, 1 + 20]
    for part, samples in zip(parts, (30, 20), strict=True):
        view = wire_view(part, wiring, ["R12"])
        times = [t for t, _ in view.currents["R12"]]
        assert len(times) == samples
        assert times[0] == pytest.approx(0.001) and times[-1] == pytest.approx(samples / 1000)
        assert view.frames["goose"] == 1
