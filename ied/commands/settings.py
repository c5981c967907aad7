"""`ied settings derive`: every relay's setting groups, from the grid model.

For each relay it sweeps the contingencies of Table III's shape (no outage, every single
line outage, every single source outage, and every line x source double contingency),
takes the peak fault current at the end of the relay's primary zone, and forms groups by the
10% rule. The groups go into the SCL the IEC 61850 way (PTOC settings per sGroup, with
setting-group control); the selection map (grid condition -> group) goes beside them in
the settings YAML the relays read. It prints R12's table beside the paper's Table III.
"""

from __future__ import annotations

import argparse
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from ied.config_paths import GRID_DESCRIPTION, MICROGRID_SCD, PAPER_TABLES, RELAY_SETTINGS
from ied.errors import UsageError
from ied.grid.contingency import (
    NONE,
    FaultCurrentTable,
    fault_current_tables,
    format_comparison,
    paper_table,
)
from ied.grid.topology import load_grid
from ied.protection.groups import (
    GridCondition,
    SettingGroups,
    derive_setting_groups,
)
from ied.protection.settings import ProtectionSettings
from ied.scl.generate import GroupSetting, generate
from ied.scl.writer import to_xml


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("settings", help="protection settings from the grid model")
    sub = p.add_subparsers(dest="settings_command", required=True)
    d = sub.add_parser("derive", help="sweep contingencies and form setting groups")
    d.add_argument("--config", type=Path, default=GRID_DESCRIPTION)
    d.add_argument("--paper", type=Path, default=PAPER_TABLES)
    d.add_argument("--relays", default=None, help="comma-separated subset (default: all)")
    d.add_argument("--settings-out", type=Path, default=RELAY_SETTINGS)
    d.add_argument("--scl-out", type=Path, default=MICROGRID_SCD)
    d.add_argument("--jobs", type=int, default=2, help="worker processes for the sweep")
    d.set_defaults(func=run)


LOAD_MARGIN = 2.0      # pickup at least twice the load current (section II.A)
RECOVERY_MARGIN = 1.1  # and 10 % above the currents after a clearing and for remote faults
MIN_PICKUP_A = 50.0    # and never below this: a relay's lowest setting (5 % of a 1000 A CT)


def condition_tables(table: FaultCurrentTable
                     ) -> tuple[dict[GridCondition, float], dict[GridCondition, float]]:
    """The table's cells as conditions: the minimum fault current of each, and the load
    floor no pickup in it may undercut: the highest of twice the relay's steady forward load
    in the condition (a reverse load cannot pick up a relay that looks forward only), 10 %
    above its peak after the clearing that leads into it, 10 % above its peak for a fault
    on a remote line (ied.grid.contingency), and MIN_PICKUP_A."""
    faults, floors = {}, {}
    for i, line in enumerate(table.rows):
        for j, source in enumerate(table.columns):
            value = float(table.values[i, j])
            if not np.isfinite(value):
                continue
            condition = GridCondition.of(() if line == NONE else (line,),
                                         () if source == NONE else (source,))
            after = np.nan_to_num(table.recovery_a[i, j], nan=0.0)
            through = np.nan_to_num(table.through_a[i, j], nan=0.0)
            faults[condition] = value
            floors[condition] = max(MIN_PICKUP_A, LOAD_MARGIN * max(0.0, float(table.load_a[i, j])),
                                    RECOVERY_MARGIN * float(max(after, through)))
    return faults, floors


def groups_for(table: FaultCurrentTable, settings: ProtectionSettings) -> SettingGroups:
    """Groups by the 10% rule over the table, each pickup above its members' load floors."""
    faults, floors = condition_tables(table)
    return derive_setting_groups(
        table.relay, faults, floors=floors, tolerance=settings.setting_group_tolerance,
        margin=settings.pickup_margin, curve=settings.default_curve,
        time_multiplier=settings.time_multiplier)


def run(args: argparse.Namespace) -> int:
    grid = load_grid(args.config)  # its GridConfigError names the file
    try:
        config: dict[str, Any] = yaml.safe_load(args.config.read_text())
        protection = ProtectionSettings.from_mapping(config["protection"])
    except (OSError, KeyError, TypeError, ValueError) as exc:
        raise UsageError(f"{args.config}: protection section unusable: {exc}") from None
    known = [r.name for r in grid.relays]
    relays = known if args.relays is None else [r.strip() for r in args.relays.split(",")]
    unknown = sorted(set(relays) - set(known))
    if unknown:
        raise UsageError(f"unknown relays: {', '.join(unknown)}")
    conditions = (1 + len(grid.lines)) * (1 + len(grid.sources))
    print(f"settings: sweeping {conditions} grid conditions for {len(relays)} relays "
          f"on {args.jobs} processes", file=sys.stderr, flush=True)
    started = time.monotonic()
    with ProcessPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        tables = fault_current_tables(grid, relays, map_fn=pool.map)
    print(f"settings: sweep done in {time.monotonic() - started:.0f} s", file=sys.stderr)
    try:
        derived = {relay: groups_for(table, protection) for relay, table in tables.items()}
    except ValueError as exc:
        raise UsageError(f"cannot form setting groups: {exc}") from None
    for relay, groups in sorted(derived.items()):
        if groups.blind:
            print(f"settings: {relay} cannot tell its zone's fault from load in "
                  f"{len(groups.blind)} of {len(groups.selection)} conditions "
                  f"(e.g. {groups.blind[0].condition}: fault {groups.blind[0].min_fault_a:g} A, "
                  f"floor {groups.blind[0].floor_a:g} A)", file=sys.stderr)
    previous: dict[str, Any] = {}
    if args.settings_out.exists():
        previous = (yaml.safe_load(args.settings_out.read_text()) or {}).get("relays", {})
    merged = {**previous, **{name: g.to_dict() for name, g in derived.items()}}
    args.settings_out.parent.mkdir(parents=True, exist_ok=True)
    args.settings_out.write_text(
        "# Setting groups and selection maps per relay, written by `ied settings derive`\n"
        "# from the grid model; the sGroup values stand in the SCD as well.\n"
        + yaml.safe_dump({"relays": dict(sorted(merged.items()))}, sort_keys=False))
    group_settings = {name: tuple(GroupSetting(g["StrVal"], g["TmMult"], g["curve"])
                                  for g in data["groups"]) for name, data in merged.items()}
    args.scl_out.write_bytes(to_xml(generate(config, group_settings)))
    for name, groups in sorted(derived.items()):
        print(f"{name}: {len(groups.groups)} groups, {groups.width_a:g} A wide, pickups "
              + ", ".join(f"{g.pickup_a:.0f}" for g in groups.groups) + " A")
    if "R12" in tables:
        paper = paper_table(yaml.safe_load(args.paper.read_text()))
        print()
        print(format_comparison(tables["R12"], paper))
    print(f"\nwrote {args.settings_out} and {args.scl_out}")
    return 0
