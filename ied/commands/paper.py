"""`ied paper`: the paper's experiment on the live fleet.

    ied paper [--tables iv,v] [--fault pole-pole|pole-ground] [--columns none,S1,...]
              [--lines L12,...] [--fleet neighbourhood|full] [--out out/paper]
    ied paper --selectivity [--lines L12,L23,...] [--out out/paper]

The tables replay runs every cell of Tables IV and V (ied/fleet/paper_tables.py) as an
`ied fleet` scenario. The fleet is started once and the cells run back to back, the grid
loading each cell's pre-fault state (ied.grid.programme); a Table V cell's failed relay is
failed silent in that cell only (ied.relay.silence). The run is then cut into one folder per
cell, DIR/<cell>/, with its report, figure, capture and logs as if it had run alone; the
whole run's capture and logs stay in DIR/runs/tables/. DIR/results.json holds one object
per cell (table, line, outage, case, r12_ms, si_ms, paper_ms, paper_si_ms, rule,
breakers_open, cleared, ...) and DIR/report.md both tables laid out as the paper's, ours
beside theirs.

The selectivity run puts a pole-pole fault in the middle of every line (no outage, fault at
100 ms, 250 ms), back to back on one whole fleet: DIR/results.json holds one object per
line (line, trips, breakers_open, cleared, selective) and DIR/report.md the table.

Exit code 1 when a cell or line did not do what the scheme should.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import yaml

from ied.config_paths import GRID_DESCRIPTION, MICROGRID_SCD, PAPER_TABLES, RELAY_SETTINGS
from ied.errors import UsageError
from ied.fleet import paper_tables
from ied.fleet.cut import cut_run
from ied.fleet.report import WrittenReport, write_report
from ied.fleet.run import FleetRun, run_scenario
from ied.grid.programme import Programme
from ied.grid.scenario import Scenario, load_scenario
from ied.grid.topology import Grid, load_grid
from ied.relay.settings_files import load_groups
from ied.scl.loader import load
from ied.scl.model import relay_names
from ied.simulator.wiring import GridWiring, grid_wiring

INCEPTION_MS = 100
DURATION_MS = 250


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("paper", help="the paper's experiment on the live fleet")
    p.add_argument("--selectivity", action="store_true",
                   help="a mid-line pole-pole fault on every line, full fleet, no outage")
    p.add_argument("--tables", default="iv,v",
                   help="which of the paper's tables to replay (default: %(default)s)")
    p.add_argument("--fault", choices=sorted(paper_tables.FAULTS), default="pole-pole")
    p.add_argument("--columns", default=None,
                   help="comma-separated source outages (default: the paper's six)")
    p.add_argument("--fleet", choices=("neighbourhood", "full"), default="neighbourhood",
                   help="relays to run for the tables: R12 and the relays of the lines at "
                        "its far bus (default), or all 40")
    p.add_argument("--lines", default=None,
                   help="comma-separated subset of the faulted lines (default: the tables' "
                        "four rows, or all 20 with --selectivity)")
    p.add_argument("--paper", type=Path, default=PAPER_TABLES,
                   help="the paper's tables (default: %(default)s)")
    p.add_argument("--scl", type=Path, default=MICROGRID_SCD)
    p.add_argument("--settings", type=Path, default=RELAY_SETTINGS)
    p.add_argument("--config", type=Path, default=GRID_DESCRIPTION)
    p.add_argument("--out", type=Path, default=Path("out/paper"))
    p.set_defaults(func=run)


def _progress(text: str) -> None:
    print(f"paper: {text}", file=sys.stderr, flush=True)


def fault_scenario(line: str, ends: list[str]) -> dict[str, Any]:
    """The selectivity case of one line: both its relays trip, only their breakers open."""
    return {"name": f"pole-pole fault on {line} at 50 %", "duration_ms": DURATION_MS,
            "fault": {"type": "pole_pole", "line": line, "position_pct": 50,
                      "resistance_ohm": 0.01, "inception_ms": INCEPTION_MS},
            "expect": {"breakers_open": sorted(ends)}}


def _subset(text: str | None, known: list[str], what: str) -> list[str]:
    if text is None:
        return known
    chosen = [x.strip() for x in text.split(",") if x.strip()]
    unknown = sorted(set(chosen) - set(known))
    if unknown or not chosen:
        raise UsageError(f"unknown {what}: {', '.join(unknown) or '(none given)'}; "
                         f"known: {', '.join(known)}")
    return chosen


def _run_cells(args: argparse.Namespace, grid: Grid, specs: Sequence[dict[str, Any]],
               folders: Sequence[Path], relays: list[str],
               name: str) -> list[tuple[Scenario, FleetRun]]:
    """The scenarios back to back on one fleet of `relays` (ied.grid.programme), each
    scenario's silenced relays failed silent in its cell, the run cut into one folder per
    scenario, each with its scenario, capture and logs. The whole run's capture and logs,
    the rests between cells with them, stay in DIR/runs/<name>/."""
    paths = []
    for spec, folder in zip(specs, folders, strict=True):
        folder.mkdir(parents=True, exist_ok=True)
        paths.append(folder / "scenario.yaml")
        paths[-1].write_text(yaml.safe_dump(dict(spec), sort_keys=False))
    scenarios = [load_scenario(path, grid) for path in paths]
    programme = Programme.back_to_back(scenarios)
    running = [r for r in relays if r not in programme.silenced_relays]
    whole = run_scenario(scl=args.scl, settings=args.settings, config=args.config,
                         scenario=paths, relays=running, rate=None,
                         silent={r: programme.silent_windows(r) for r in running},
                         out=args.out / "runs" / name,
                         progress=lambda text: _progress(f"{name}: {text}"))
    cells = cut_run(whole, "GRID", folders)
    return list(zip(scenarios, cells, strict=True))


def _report(args: argparse.Namespace, wiring: GridWiring, scenario: Scenario, run: FleetRun,
            out: Path, watch: list[str], also_watch: list[str]) -> WrittenReport:
    shown = [*watch, *also_watch]
    return write_report(run, wiring, scenario, out, watch,
                        {r: load_groups(args.settings, r) for r in shown}, also_watch)


def run(args: argparse.Namespace) -> int:
    doc = load(args.scl)
    grid = load_grid(args.config)
    wiring = grid_wiring(doc, "GRID")
    if not args.settings.exists():
        raise UsageError(f"{args.settings}: no such settings file (run `ied settings derive`)")
    relays = relay_names(doc)
    if args.selectivity:
        lines = _subset(args.lines, [ln.name for ln in grid.lines], "lines")
        return _selectivity(args, grid, wiring, relays, lines)
    return _tables(args, grid, wiring, relays)


def _tables(args: argparse.Namespace, grid: Grid, wiring: GridWiring,
            relays: list[str]) -> int:
    try:
        times = yaml.safe_load(args.paper.read_text())["R12_operation_time_ms"]
    except (OSError, yaml.YAMLError, KeyError, TypeError) as exc:
        raise UsageError(f"{args.paper}: no R12_operation_time_ms table ({exc})") from None
    tables = _subset(args.tables.upper(), list(paper_tables.TABLES), "tables")
    columns = _subset(args.columns, list(times["columns"]), "columns")
    rows = _subset(args.lines, list(paper_tables.ROWS), "lines")
    fleet = paper_tables.neighbourhood(grid) if args.fleet == "neighbourhood" else relays
    cells = paper_tables.cells(tables, columns, args.fault, rows)
    specs = {cell: paper_tables.scenario(cell, grid) for cell in cells}
    _progress(f"{len(cells)} cells back to back on one fleet of {len(fleet)} relays, "
              "each Table V cell's failed relay silent in it")
    done = _run_cells(args, grid, [specs[c] for c in cells],
                      [args.out / c.slug for c in cells], fleet, "tables")
    results = []
    for k, (cell, (scenario, cell_run)) in enumerate(zip(cells, done, strict=True), start=1):
        running = [r for r in fleet if r not in scenario.silenced_relays]
        result, summary = _table_result(args, grid, wiring, times, cell, scenario,
                                        cell_run, running)
        results.append(result)
        _progress(f"[{k}/{len(cells)}] {cell.slug}: {summary}")
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "results.json").write_text(json.dumps(results, indent=1) + "\n")
    label = (f"R12 and the relays of the lines at {paper_tables.bus_of_adjacent(grid)} "
             f"({', '.join(fleet)})" if args.fleet == "neighbourhood"
             else f"all {len(relays)} relays")
    text = paper_tables.report(results, columns, label)
    (args.out / "report.md").write_text(text)
    print(text)
    return 0 if all(r["as_expected"] for r in results) else 1


def _table_result(args: argparse.Namespace, grid: Grid, wiring: GridWiring,
                  times: dict[str, Any], cell: paper_tables.Cell, scenario: Scenario,
                  run: FleetRun, running: list[str]) -> tuple[dict[str, Any], str]:
    """One cell's report, its results.json object, and a line for the progress."""
    ends = sorted(r.name for r in grid.relays if r.line == cell.line)
    watched = paper_tables.WATCHED
    written = _report(args, wiring, scenario, run, args.out / cell.slug, ends, [watched])
    paper_ms, paper_si_ms = paper_tables.paper_values(cell, times)
    expected = paper_tables.expected_breakers(cell, grid, running)
    result: dict[str, Any] = {
        "table": cell.table, "line": cell.line, "outage": cell.outage, "case": cell.case,
        "fault": cell.fault,
        "r12_ms": (None if watched not in written.trips
                   else _rounded(written.trip_frames_ms.get(watched))),
        "si_ms": _rounded(written.idmt_ms.get(watched)),
        "r12_peak_a": round(written.peak_a.get(watched, 0.0), 2),
        "r12_pickup_a": written.pickup_a.get(watched),
        "paper_ms": paper_ms, "paper_si_ms": paper_si_ms,
        "rule": written.trips.get(watched),
        "trips": dict(sorted(written.trips.items())),
        "breakers_open": sorted(written.opened), "expected_open": sorted(expected),
        "failed_relay": paper_tables.failed_relay(cell, grid),
        "cleared": written.cleared,
    }
    ok, why = paper_tables.judge(cell, result, expected, paper_ms)
    result.update(as_expected=ok, why=why)
    summary = (("as expected" if ok else f"NOT as expected ({why})")
               + f"; R12 {paper_tables.fmt_ms(result['r12_ms'])} ms; trips "
               + f"{_trips(written.trips)}; breakers open "
               + (", ".join(sorted(written.opened)) or "none"))
    return result, summary


def _selectivity(args: argparse.Namespace, grid: Grid, wiring: GridWiring,
                 relays: list[str], lines: list[str]) -> int:
    ends = {line: sorted(r.name for r in grid.relays if r.line == line) for line in lines}
    _progress(f"{len(lines)} lines back to back on one fleet of {len(relays)} relays")
    done = _run_cells(args, grid, [fault_scenario(line, ends[line]) for line in lines],
                      [args.out / line for line in lines], relays, "selectivity")
    results = []
    for k, (line, (scenario, run)) in enumerate(zip(lines, done, strict=True), start=1):
        written = _report(args, wiring, scenario, run, args.out / line, ends[line], [])
        trips, opened, cleared = written.trips, written.opened, written.cleared
        selective = opened == frozenset(ends[line]) and set(trips) == set(ends[line]) \
            and cleared
        results.append({"line": line, "trips": dict(sorted(trips.items())),
                        "breakers_open": sorted(opened), "cleared": cleared,
                        "selective": selective})
        _progress(f"[{k}/{len(lines)}] {line}: "
                  + ("selective" if selective else "NOT selective")
                  + f"; trips {_trips(trips)}; breakers open {', '.join(sorted(opened))}")
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "results.json").write_text(json.dumps(results, indent=1) + "\n")
    report = selectivity_report(results)
    (args.out / "report.md").write_text(report)
    print(report)
    return 0 if all(r["selective"] for r in results) else 1


def _rounded(ms: float | None) -> float | None:
    return None if ms is None else round(ms, 3)


def _trips(trips: dict[str, int]) -> str:
    return ", ".join(f"{r} (rule {rule})" for r, rule in sorted(trips.items())) or "none"


def selectivity_report(results: list[dict[str, Any]]) -> str:
    good = sum(r["selective"] for r in results)
    lines = ["# Selectivity: a pole-pole fault in the middle of each line, whole fleet", "",
             f"**{good} of {len(results)} lines cleared by exactly their own two breakers, "
             "with no other relay tripping.**", "",
             "| line | trips (rule) | breakers open | fault current ended | selective |",
             "|---|---|---|---|---|"]
    lines += [f"| {r['line']} | {_trips(r['trips'])} | {', '.join(r['breakers_open'])} | "
              f"{'yes' if r['cleared'] else 'NO'} | {'yes' if r['selective'] else 'NO'} |"
              for r in results]
    lines += ["", "Each line's report, capture and logs are in its folder."]
    return "\n".join(lines) + "\n"
