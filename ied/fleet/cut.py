"""A programme's run (ied.grid.programme) cut into its cells: each cell's folder gets the
capture and the logs of its stretch of the run, from its start to its end, model time
counted from the cell's start, as if the cell had run alone, so the fleet's report reads it
as it reads a single run. The rest between two cells (the programme's, not the scenario's)
stays in the whole run's capture and logs only.

A record with a model time (a relay's decisions, the grid's events) goes to the cell whose
window holds that time; one without (a relay's supervision, the runner's notes) goes by its
wall-clock timestamp against the grid's records of each cell's start and end; what came
before the first cell (the IEDs' start-up) goes to every cell. The grid's start and stop
records of a cell are its own: its outages and fault, its model and wall time, the breakers
it left open. A relay's start-up record carries the setting group it held when the cell
began.
"""

from __future__ import annotations

import bisect
import json
import math
from collections.abc import Sequence
from dataclasses import replace
from datetime import datetime
from pathlib import Path
from typing import Any

from ied.fleet.decisions import Log
from ied.fleet.lab import LabError
from ied.fleet.run import FleetRun, read_logs
from ied.fleet.wire_clock import SampleClock
from ied.grid.programme import SAME_INSTANT_S
from ied.link.pcap import PcapReader, PcapWriter
from ied.render import decode_packet
from ied.runtime.log_events import (
    CELL_ENDED,
    CELL_STARTED,
    GRID_RUNNING,
    GRID_STOPPED,
    RELAY_RUNNING,
)

MODEL_TIMES = ("time", "deadline", "model_time_s", "opens_at_s", "fault_inception_s")


def _model_time(record: dict[str, Any]) -> float | None:
    value = record.get("time", record.get("model_time_s"))
    return value if isinstance(value, int | float) else None


def _wall(record: dict[str, Any]) -> float | None:
    stamp = record.get("timestamp")
    try:
        return datetime.fromisoformat(stamp).timestamp() if isinstance(stamp, str) else None
    except ValueError:
        return None


def _shifted(record: dict[str, Any], by: float) -> dict[str, Any]:
    return {key: (round(value - by, 9) if key in MODEL_TIMES and isinstance(value, int | float)
                  else value) for key, value in record.items()}


def _window(starts: Sequence[float], ends: Sequence[float], at: float) -> int | None:
    """The cell whose [start, end] holds `at`; None in a rest between two."""
    k = bisect.bisect_right(starts, at + SAME_INSTANT_S) - 1
    return k if k >= 0 and at <= ends[k] + SAME_INSTANT_S else None


def cell_windows(grid_log: Log) -> list[tuple[float, float]]:
    """The model time each cell of the programme began and ended at, from the grid's log."""
    ends = {r["cell"]: float(r["model_time_s"]) for r in grid_log
            if r.get("event") == CELL_ENDED}
    starts = [float(r["model_time_s"]) for r in grid_log if r.get("event") == CELL_STARTED]
    return [(start, ends.get(k, math.inf)) for k, start in enumerate(starts)]


def cut_logs(logs: dict[str, Log], grid_name: str) -> list[dict[str, Log]]:
    """Each cell's logs, from the whole run's (pure: records in, records out)."""
    grid_log = logs[grid_name]
    started = [r for r in grid_log if r.get("event") == CELL_STARTED]
    ended = {r["cell"]: r for r in grid_log if r.get("event") == CELL_ENDED}
    running = next((r for r in grid_log if r.get("event") == GRID_RUNNING), {})
    if not started or len(ended) != len(started):
        raise LabError(f"the grid logged {len(started)} cell starts and {len(ended)} cell "
                       "ends: the programme did not run to its end")
    starts = [float(r["model_time_s"]) for r in started]
    ends = [float(ended[k]["model_time_s"]) for k in range(len(started))]
    walls = [_wall(r) or 0.0 for r in started]
    wall_ends = [_wall(ended[k]) or math.inf for k in range(len(started))]
    cells: list[dict[str, Log]] = [{} for _ in started]
    for name, records in logs.items():
        per_cell: list[Log] = [[] for _ in started]
        for record in records:
            if name == grid_name and record.get("event") in (GRID_RUNNING, GRID_STOPPED,
                                                              CELL_STARTED, CELL_ENDED):
                continue
            at, wall = _model_time(record), _wall(record)
            if at is not None:
                k = _window(starts, ends, at)
            elif wall is not None and wall >= walls[0]:
                k = _window(walls, wall_ends, wall)
            else:  # start-up: every cell's
                for log in per_cell:
                    log.append(record)
                continue
            if k is not None:
                per_cell[k].append(_shifted(record, starts[k]))
        for k, log in enumerate(per_cell):
            cells[k][name] = log
    for k, (start, cell) in enumerate(zip(starts, started, strict=True)):
        end = ended[k]
        model_s = float(end["model_time_s"]) - start
        wall_s = float(end["wall_time_s"])
        cells[k][grid_name] = [
            {**running, "scenario": cell["scenario"],
             "outages": {"lines": cell["line_outages"], "sources": cell["source_outages"]},
             "fault": cell["fault"],
             "fault_inception_s": (None if cell["fault_inception_s"] is None
                                   else round(cell["fault_inception_s"] - start, 9))},
            *cells[k][grid_name],
            {"event": GRID_STOPPED, "level": "info", "timestamp": end.get("timestamp"),
             "model_time_s": round(model_s, 6), "wall_time_s": wall_s,
             "real_time_factor": round(model_s / wall_s, 3) if wall_s else None,
             "breakers_open": end["breakers_open"], "cell": k},
        ]
        for name, log in cells[k].items():
            if name != grid_name:
                cells[k][name] = _group_at_start(logs[name], log, start)
    return cells


def _group_at_start(whole: Log, cell: Log, start: float) -> Log:
    """The relay's start-up record with the group it held when the cell began."""
    changes = [r for r in whole if r.get("decision") == "GroupChange"
               and isinstance(r.get("time"), int | float)
               and r["time"] < start - SAME_INSTANT_S]  # the cell's own change is in its log
    if not changes:
        return cell
    group = changes[-1]["group"]
    return [{**r, "group": group} if r.get("event") == RELAY_RUNNING else r for r in cell]


def cut_capture(capture: Path, windows: Sequence[tuple[float, float]],
                targets: Sequence[Path]) -> list[int]:
    """Write each cell's frames to its target: an SV frame by its sample's model time (the
    cell's first sample comes one period after its start, its last at its end), any other
    frame by the time of the latest sample before it. Frames of the rests between cells go
    to none. Returns the frames written per cell."""
    starts = [start for start, _ in windows]
    ends = [end for _, end in windows]
    clock = SampleClock()
    counts = [0] * len(targets)
    writers = [PcapWriter(t) for t in targets]
    try:
        with PcapReader(capture) as reader:
            for packet in reader:
                record = decode_packet(packet.index, *packet.l2())
                at, late = clock.now, 0.0
                if record is not None and record.get("protocol") == "sv" and record["asdus"]:
                    first = record["asdus"][0]
                    at, late = clock.sample(first), 0.5 / (first["smpRate"] or 1)
                    for asdu in record["asdus"][1:]:
                        clock.sample(asdu)
                k = _window(starts, ends, at - late)  # a sample at a start is the rest's
                if k is not None:
                    writers[k].write(packet.data, packet.timestamp)
                    counts[k] += 1
    finally:
        for writer in writers:
            writer.close()
    return counts


def cut_run(run: FleetRun, grid_name: str, folders: Sequence[Path]) -> list[FleetRun]:
    """The run's cells, each written to its folder (logs/, capture.pcap) as a run of its
    own. The kernel's drop count is the whole run's: the capture cannot tell whose frames
    it lost. Relay restarts are the whole run's too, and not carried into the cells (the
    paper's programmes kill no relay)."""
    logs = read_logs(run)
    cells = cut_logs(logs, grid_name)
    if len(cells) != len(folders):
        raise LabError(f"the grid ran {len(cells)} cells, not {len(folders)}")
    for folder in folders:
        (folder / "logs").mkdir(parents=True, exist_ok=True)
    counts = cut_capture(run.capture, cell_windows(logs[grid_name]),
                         [f / "capture.pcap" for f in folders])
    runs = []
    for folder, cell, captured in zip(folders, cells, counts, strict=True):
        paths = {}
        for name, records in cell.items():
            paths[name] = folder / "logs" / f"{name}.jsonl"
            paths[name].write_text("".join(json.dumps(r) + "\n" for r in records))
        runs.append(replace(run, capture=folder / "capture.pcap", logs=paths,
                            captured=captured, restarts=(), goose_events={}))
    return runs
