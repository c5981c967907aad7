"""`ied paper --selectivity`: a pole-pole fault in the middle of every line, one after
another on the whole fleet, and whether exactly that line's two breakers cleared it.

    ied paper --selectivity [--lines L12,L23,...] [--out out/paper]

Each line runs as its own `ied fleet` scenario (no outage, fault at 100 ms, 250 ms) with its
report, capture and logs under DIR/<line>/. DIR/results.json holds one object per line
(line, trips, breakers_open, cleared, selective) and DIR/report.md the table. Exit code 1
when a line was not cleared by exactly its own two breakers. The Tables IV/V replay
(`--tables`) is not built yet.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

import yaml

from ied.cli import UsageError
from ied.commands.fleet import DEFAULT_SCL, RELAY_TYPE
from ied.commands.relay import DEFAULT_CONFIG, DEFAULT_SETTINGS, load_groups
from ied.fleet.lab import LabError
from ied.fleet.report import write_report
from ied.fleet.run import run_scenario
from ied.grid.scenario import ScenarioError, load_scenario
from ied.grid.topology import GridConfigError, load_grid
from ied.gridied.wiring import grid_wiring
from ied.scl.errors import SclError
from ied.scl.loader import load

INCEPTION_MS = 100
DURATION_MS = 250


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("paper", help="the paper's experiment on the live fleet")
    p.add_argument("--selectivity", action="store_true",
                   help="a mid-line pole-pole fault on every line, full fleet, no outage")
    p.add_argument("--lines", default=None, help="comma-separated subset (default: all 20)")
    p.add_argument("--scl", type=Path, default=DEFAULT_SCL)
    p.add_argument("--settings", type=Path, default=DEFAULT_SETTINGS)
    p.add_argument("--config", type=Path, default=DEFAULT_CONFIG)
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


def run(args: argparse.Namespace) -> int:
    if not args.selectivity:
        raise UsageError("only --selectivity is built so far; the Tables IV/V replay is not")
    try:
        doc = load(args.scl)
        grid = load_grid(args.config)
        wiring = grid_wiring(doc, "GRID")
    except (SclError, GridConfigError, OSError) as exc:
        raise UsageError(str(exc)) from None
    if not args.settings.exists():
        raise UsageError(f"{args.settings}: no such settings file (run `ied settings derive`)")
    known = [ln.name for ln in grid.lines]
    lines = known if args.lines is None else [x.strip() for x in args.lines.split(",")]
    unknown = sorted(set(lines) - set(known))
    if unknown:
        raise UsageError(f"unknown lines: {', '.join(unknown)}")
    relays = [ied.name for ied in doc.ieds if ied.type == RELAY_TYPE]
    results = []
    for k, line in enumerate(lines, start=1):
        ends = sorted(r.name for r in grid.relays if r.line == line)
        out = args.out / line
        out.mkdir(parents=True, exist_ok=True)
        path = out / "scenario.yaml"
        path.write_text(yaml.safe_dump(fault_scenario(line, ends), sort_keys=False))
        try:
            scenario = load_scenario(path, grid)
            _progress(f"[{k}/{len(lines)}] {scenario.name}: {len(relays)} relays")
            fleet = run_scenario(scl=args.scl, settings=args.settings, config=args.config,
                                 scenario=path, relays=relays, rate=None, out=out,
                                 progress=lambda text: None)
        except ScenarioError as exc:
            raise UsageError(str(exc)) from None
        except LabError as exc:
            raise UsageError(f"lab: {exc}") from None
        written = write_report(fleet, wiring, scenario, out, ends,
                               {r: load_groups(args.settings, r) for r in ends})
        trips, opened, cleared = written.trips, written.opened, written.cleared
        selective = opened == frozenset(ends) and set(trips) == set(ends) and cleared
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
