"""`ied fleet`: the main job. The 14-bus microgrid's relays and the grid-state publisher as
processes in network namespaces, one fault scenario, a capture and a report.

    ied fleet [--scenario configs/scenarios/l12-pole-pole.yaml] [--relays R12,R21,...]
              [--kill R21@fault+5ms ...] [--restart-after MS]
              [--impair loss=20%,duplicate=5%,reorder=25%,jitter_ms=5 [--baseline]]
              [--keys FILE]

Silenced relays of the scenario are not started, so their neighbours hear nothing from
them. A relay that dies while the scenario runs is started again (ied.fleet.supervisor);
`--kill` kills one with SIGKILL at a model instant to show what that does. `--keys` goes
to every process: the streams the key file lists are signed and must carry a valid IEC
62351-6 tag everywhere (`ied keys generate` writes one for the SCD). Output:
out/capture.pcap, out/logs/*.jsonl, out/report.md, out/currents.png (.svg).
"""

from __future__ import annotations

import argparse
import sys
from functools import partial
from pathlib import Path

from ied.commands.common import add_keys_arg, load_keys
from ied.config_paths import CONFIGS, GRID_DESCRIPTION, MICROGRID_SCD, RELAY_SETTINGS, DefaultFile
from ied.errors import UsageError
from ied.fleet.impaired import ImpairmentPlan
from ied.fleet.report import write_report
from ied.fleet.run import run_scenario
from ied.fleet.supervisor import RESTART_LIMIT, parse_kill
from ied.grid.scenario import load_scenario
from ied.grid.topology import load_grid
from ied.link.impairment import parse_spec
from ied.relay.settings_files import load_groups
from ied.scl.loader import load
from ied.scl.model import relay_names
from ied.simulator.wiring import grid_wiring

DEFAULT_SCENARIO = DefaultFile(CONFIGS, "scenarios/l12-pole-pole.yaml")


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("fleet", help="run the relay fleet through a fault scenario")
    p.add_argument("--scl", type=Path, default=MICROGRID_SCD)
    p.add_argument("--settings", type=Path, default=RELAY_SETTINGS)
    p.add_argument("--config", type=Path, default=GRID_DESCRIPTION)
    p.add_argument("--scenario", type=Path, default=DEFAULT_SCENARIO)
    p.add_argument("--relays", default=None,
                   help="comma-separated relays to run (default: every relay in the SCL)")
    p.add_argument("--rate", type=float, default=None,
                   help="SV samples/s per merging unit (default: the SCD's smpRate, 1000: "
                        "what 40 relay processes and the simulator hold on 2 cores)")
    p.add_argument("--kill", action="append", default=[], metavar="RELAY@WHEN",
                   help="SIGKILL a relay when the model time reaches WHEN: 100ms, fault, "
                        "fault+5ms or fault-20ms (from the scenario's fault inception); "
                        "repeatable")
    p.add_argument("--restart-after", type=float, default=0.0, metavar="MS",
                   help="model time between a relay's death and its restart (default 0: at "
                        f"once; at most {RESTART_LIMIT} restarts per relay)")
    p.add_argument("--impair", default=None, metavar="SPEC",
                   help="run behind the impairment stage: e.g. loss=20%%,duplicate=5%%,"
                        "reorder=25%%,jitter_ms=5 (also delay_ms, direction=to-host|"
                        "from-host|both, sv=1 to impair Sampled Values too; default GOOSE "
                        "only)")
    p.add_argument("--impair-ports", default=None, metavar="IEDS",
                   help="comma-separated IEDs whose ports are impaired (default: every "
                        "running IED, GRID included)")
    p.add_argument("--impair-seed", type=int, default=1)
    p.add_argument("--baseline", action="store_true",
                   help="with --impair: run the scenario unimpaired first (into "
                        "OUT/unimpaired) and report decisions and operate times against it")
    p.add_argument("--out", type=Path, default=Path("out"))
    add_keys_arg(p)
    p.set_defaults(func=run)


def _progress(text: str) -> None:
    print(f"fleet: {text}", file=sys.stderr, flush=True)


def impairment_plan(args: argparse.Namespace, running: list[str]) -> ImpairmentPlan | None:
    """--impair and its options, checked against the IEDs that run."""
    if args.impair is None:
        if args.impair_ports is not None or args.baseline:
            raise UsageError("--impair-ports and --baseline go with --impair")
        return None
    try:
        spec = parse_spec(args.impair)
    except ValueError as exc:
        raise UsageError(f"--impair: {exc}") from None
    if args.impair_ports is None:
        return ImpairmentPlan(spec, None, args.impair_seed)
    ports = frozenset(p.strip() for p in args.impair_ports.split(","))
    unknown = sorted(ports - set(running))
    if unknown:
        raise UsageError(f"--impair-ports: not running in this scenario: {', '.join(unknown)}")
    return ImpairmentPlan(spec, ports, args.impair_seed)


def run(args: argparse.Namespace) -> int:
    doc = load(args.scl)
    grid = load_grid(args.config)
    scenario = load_scenario(args.scenario, grid)
    wiring = grid_wiring(doc, "GRID")
    if not args.settings.exists():
        raise UsageError(f"{args.settings}: no such settings file (run `ied settings derive`)")
    known = relay_names(doc)
    relays = known if args.relays is None else [r.strip() for r in args.relays.split(",")]
    unknown = sorted(set(relays) - set(known))
    if unknown:
        raise UsageError(f"not relays of {args.scl}: {', '.join(unknown)}")
    running = [r for r in relays if r not in scenario.silenced_relays]
    inception = scenario.fault_inception_s if scenario.fault is not None else None
    kills = [parse_kill(text, inception) for text in args.kill]
    not_running = sorted({k.relay for k in kills} - set(running))
    if not_running:
        raise UsageError(f"--kill: not running in this fleet: {', '.join(not_running)}")
    if args.restart_after < 0:
        raise UsageError("--restart-after must not be negative")
    plan = impairment_plan(args, [wiring.name, *running])
    keys = load_keys(args)  # a bad file stops here, not in 40 processes
    if scenario.fault is not None:
        watch = [r.name for r in grid.relays if r.line == scenario.fault.line]
    else:
        watch = running[:2]
    args.out.mkdir(parents=True, exist_ok=True)
    _progress(f"scenario: {scenario.name}; {len(running)} relays"
              + (f" ({', '.join(scenario.silenced_relays)} silent)"
                 if scenario.silenced_relays else "")
              + (f"; authenticated: the {len(keys.rings)} streams of {args.keys}"
                 if keys is not None else ""))
    this_fleet = partial(run_scenario, scl=args.scl, settings=args.settings, config=args.config,
                         scenario=args.scenario, relays=running, rate=args.rate,
                         progress=_progress, keys=args.keys)
    baseline = None
    if args.baseline:
        _progress("the unimpaired run first, for the comparison")
        baseline = this_fleet(out=args.out / "unimpaired")
    result = this_fleet(out=args.out, kills=kills, restart_after=args.restart_after / 1000,
                        impairment=plan)
    groups = {r: load_groups(args.settings, r) for r in watch if r in running}
    report = write_report(result, wiring, scenario, args.out, watch, groups,
                          baseline=baseline).path
    print(report.read_text())
    _progress(f"report: {report}, picture: {args.out / 'currents.png'}, "
              f"capture: {result.capture}")
    return 0
