"""`ied top`: a live view of a running fleet, native or compose, from its relays' status
sockets, refreshed about once a second.

    ied top [--run-dir DIR] [--interval S] [--once]

Per relay: the Fig. 7 state, the active setting group, the current against the pickup, a
trip, the stale peers and the frame counters. `ied fleet` keeps its sockets in OUT/run;
under compose, `docker compose exec grid ied top` reads the shared /run/ied. Ctrl-C ends it.
"""

from __future__ import annotations

import argparse
import signal
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ied.errors import UsageError
from ied.relay.status import STATUS_DIR, SUFFIX, query

if TYPE_CHECKING:
    from rich.table import Table

STATE_STYLE = {"IDLE": "green", "WINDOW": "yellow", "DELAYED": "yellow", "TRIPPED": "bold red"}


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("top", help="live view of a running fleet's relays")
    p.add_argument("--run-dir", type=Path, default=STATUS_DIR,
                   help="folder of the relays' status sockets (default: %(default)s, or "
                        "$IED_RUN_DIR; `ied fleet` uses OUT/run)")
    p.add_argument("--interval", type=float, default=1.0, help="seconds between refreshes")
    p.add_argument("--once", action="store_true", help="print the table once and exit")
    p.set_defaults(func=run)


def statuses(run_dir: Path) -> dict[str, dict[str, Any] | None]:
    """Each relay's status by name; None for one whose socket does not answer."""
    out: dict[str, dict[str, Any] | None] = {}
    for path in sorted(run_dir.glob(f"*{SUFFIX}"), key=lambda p: _order(p.stem)):
        try:
            out[path.stem] = query(path, timeout=0.5)
        except (OSError, ValueError):
            out[path.stem] = None
    return out


def _order(name: str) -> tuple[int, str]:
    digits = "".join(c for c in name if c.isdigit())
    return (int(digits) if digits else 0, name)


def _counted(counts: dict[str, int], kind: str) -> int:
    return sum(n for key, n in counts.items() if key.startswith(f"{kind}:"))


def table(relays: dict[str, dict[str, Any] | None], run_dir: Path) -> Table:
    from rich.table import Table  # here: every `ied` process imports this module

    t = Table(title=f"ied top: {len(relays)} relays in {run_dir}  ({time.strftime('%X')})",
              title_justify="left", expand=False)
    for name, justify in (("relay", "left"), ("state", "left"), ("grp", "right"),
                          ("I (A)", "right"), ("pickup (A)", "right"), ("trip", "left"),
                          ("neighbours up", "left"), ("stale", "left"),
                          ("GOOSE ok/rej", "right"), ("SV ok/rej", "right")):
        t.add_column(name, justify=justify, no_wrap=True)  # type: ignore[arg-type]
    for name, s in relays.items():
        if s is None:
            t.add_row(name, "[dim]not answering[/dim]", *[""] * 8)
            continue
        goose, sv = s["counters"]["goose"], s["counters"]["sv"]
        current = s.get("current_a")
        t.add_row(
            name, f"[{STATE_STYLE.get(s['state'], 'white')}]{s['state']}[/]",
            str(s["active_group"]), "-" if current is None else f"{current:.1f}",
            f"{s['pickup_a']:.1f}", "[bold red]TRIP[/]" if s["tripped"] else "",
            " ".join(s["neighbours_picked_up"]), " ".join(s["stale_streams"]) or "",
            f"{_counted(goose, 'accepted')}/{_counted(goose, 'rejected')}",
            f"{_counted(sv, 'accepted')}/{_counted(sv, 'rejected')}")
    return t


def run(args: argparse.Namespace) -> int:
    if args.interval <= 0:
        raise UsageError("--interval must be positive")
    if not args.run_dir.is_dir():
        raise UsageError(f"{args.run_dir}: no such folder (is a fleet running? --run-dir)")
    from rich.console import Console
    from rich.live import Live

    console = Console()
    if not console.is_terminal:  # a pipe or a file: as wide as the table, not 80 columns
        console = Console(width=160)
    if args.once:
        relays = statuses(args.run_dir)
        if not relays:
            raise UsageError(f"{args.run_dir}: no relay status sockets")
        console.print(table(relays, args.run_dir))
        return 0
    stopping = False

    def stop(*_: object) -> None:
        nonlocal stopping
        stopping = True

    # Both explicitly: a process started in the background of a non-interactive shell
    # inherits SIGINT ignored, and Python then installs no KeyboardInterrupt for it.
    signal.signal(signal.SIGTERM, stop)
    signal.signal(signal.SIGINT, stop)
    try:
        with Live(table(statuses(args.run_dir), args.run_dir), console=console,
                  refresh_per_second=4, screen=False) as live:
            while not stopping:
                time.sleep(args.interval)
                live.update(table(statuses(args.run_dir), args.run_dir))
    except KeyboardInterrupt:  # Ctrl-C before the handlers were in place
        pass
    return 0
