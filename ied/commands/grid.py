"""`ied grid`: the grid-state publisher, standing in for the paper's OPAL-RT simulator.

    ied grid --scl scl/microgrid.scd --iface eth0 [--scenario FILE] [--rate N]

It runs the grid model at the pace of the wall clock, sends every merging unit's currents as
Sampled Values and the grid condition as GOOSE, and opens a relay's breaker 24 ms after its
trip GOOSE arrives. When the host cannot keep pace it slows the simulation down, says so in
the log, and never skips a sample. Fault inception and every breaker operation are logged
with model and wall-clock time.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import yaml

from ied.cli import UsageError
from ied.commands.common import add_iface_args, open_link
from ied.grid.scenario import Scenario, ScenarioError, load_scenario
from ied.grid.topology import GridConfigError, load_grid
from ied.gridied.node import GridNode, GridOutput
from ied.gridied.wiring import grid_wiring
from ied.protection.settings import ProtectionSettings
from ied.runtime.logging import configure, get_logger
from ied.runtime.loop import Loop
from ied.scl.errors import SclError
from ied.scl.loader import load

MAX_LAG = 0.020       # seconds behind schedule before the simulation slows down
REPORT_EVERY = 1.0    # seconds between "behind real time" warnings


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("grid", help="run the grid-state publisher (the simulator)")
    p.add_argument("--scl", type=Path, required=True)
    p.add_argument("--ied", default="GRID", help="the grid IED's name in the SCL")
    add_iface_args(p)
    p.add_argument("--scenario", type=Path, default=None, help="scenario YAML")
    p.add_argument("--config", type=Path, default=Path("configs/microgrid.yaml"))
    p.add_argument("--rate", type=float, default=None,
                   help="samples/s (default: the merging units' smpRate from SCL)")
    p.add_argument("--duration", type=float, default=None,
                   help="seconds of model time (default: the scenario's, else forever)")
    p.add_argument("--merging-units", default=None,
                   help="comma-separated merging units to send (default: all)")
    p.add_argument("--simulation", action="store_true")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    try:
        grid = load_grid(args.config)
        protection = ProtectionSettings.from_mapping(
            yaml.safe_load(args.config.read_text())["protection"])
        scenario = (load_scenario(args.scenario, grid) if args.scenario
                    else Scenario("steady state", float("inf")))
        wiring = grid_wiring(load(args.scl), args.ied)
    except (GridConfigError, ScenarioError, SclError, OSError, KeyError, ValueError) as exc:
        raise UsageError(str(exc)) from None
    rate = args.rate or wiring.merging_units[0].stream.smp_rate
    units = None
    if args.merging_units is not None:
        units = frozenset(u.strip() for u in args.merging_units.split(","))
        unknown = sorted(units - {mu.name for mu in wiring.merging_units})
        if unknown:
            raise UsageError(f"unknown merging units: {', '.join(unknown)}")
    duration = args.duration if args.duration is not None else scenario.duration_s
    configure()
    log = get_logger(ied=args.ied, scenario=scenario.name)
    link = open_link(args)
    loop = Loop()
    loop.install_signal_handlers()
    try:
        node = GridNode(wiring, scenario.build_model(grid), link.mac, sample_rate=rate,
                        clearing=protection.coordination.clearing, start=loop.clock(),
                        silent=frozenset(scenario.silenced_relays), simulation=args.simulation,
                        merging_units=units)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    given_up = 0.0
    last_warning = -REPORT_EVERY

    def emit(out: GridOutput) -> None:
        for frame in out.frames:
            link.send(frame)
        for event in out.events:
            log.info(event.pop("event"), **event)

    def on_timer(now: float) -> None:
        """One sample per call, so the loop reads the relays' frames in between."""
        nonlocal given_up, last_warning
        if node.next_sample() <= now:
            lag = now - node.next_sample()
            if lag > MAX_LAG:
                given_up += node.rebase(now)
                if now - last_warning >= REPORT_EVERY:
                    last_warning = now
                    log.warning("behind real time: slowing the simulation down",
                                lag_ms=round(lag * 1000, 1), model_time_s=node.model.time_s,
                                seconds_given_up=round(given_up, 3))
            emit(node.sample(now, time.time()))
            if node.model.time_s >= duration:
                loop.stop()
        emit(node.poll(now, time.time()))

    loop.add_link(link, lambda frame, now: emit(node.receive(frame, now)))
    loop.add_timer(node, on_timer)
    emit(node.start(loop.clock(), time.time()))
    log.info("grid running", iface=args.iface, rate=rate, steps_per_sample=node.steps,
             merging_units=len(units) if units is not None else len(wiring.merging_units),
             outages={
                 "lines": list(scenario.line_outages), "sources": list(scenario.source_outages)},
             fault=str(scenario.fault) if scenario.fault else None,
             fault_inception_s=scenario.fault_inception_s if scenario.fault else None)
    started = time.monotonic()
    try:
        loop.run()
    finally:
        link.close()
    wall = time.monotonic() - started
    log.info("grid stopped", model_time_s=round(node.model.time_s, 6), wall_time_s=round(wall, 3),
             real_time_factor=round(node.model.time_s / wall, 3) if wall else None,
             seconds_given_up=round(given_up, 3), breakers_open=sorted(
                 r for r, closed in node.model.breakers.items() if not closed))
    return 0
