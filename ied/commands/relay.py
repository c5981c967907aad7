"""`ied relay`: one relay IED as a process, configured from SCL.

    ied relay --scl scl/microgrid.scd --ied R12 --iface eth0 [--settings FILE] [--simulation]
              [--keys FILE] [--silent START:END ...]

It publishes its status GOOSE, subscribes to what its ExtRefs name, runs the Fig. 7 machine
and logs every decision as a JSON line. SIGTERM stops it cleanly. A read-only status query
is served on a Unix socket (`ied status R12`); beside it, `R12.pace` tells the simulator
which sample the relay has processed, and the relay's communication runs on the fleet clock
the simulator publishes there (docs/pacing.md). With `--keys`, the streams the key file lists
are signed or must carry a valid IEC 62351-6 tag (ied.security.streams). `--silent 1:2`
fails the relay silent from model second 1 to 2 (ied.relay.silence). Exit codes: 2
configuration, 3 link.

GOOSE and SV arrive on two rings of their own (docs/flood.md): a GOOSE flood fills only the
GOOSE ring, where the kernel drops what the relay cannot take. Each wake-up takes the two
rings' frames in the order they arrived, a bounded number of them, and a bounded number of
GOOSE frames ahead of a sample, so the merging unit's samples, the timers and the status
socket get their turn whatever arrives.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from ied.commands.common import add_iface_args, load_keys, open_link
from ied.config_paths import GRID_DESCRIPTION, RELAY_SETTINGS
from ied.goose.stream import GOOSE_ETHERTYPE
from ied.link.raw import RawLink
from ied.relay.node import NOTHING, RelayNode
from ied.relay.settings_files import load_groups, load_protection
from ied.relay.silence import SilentWindow
from ied.relay.status import STATUS_DIR, StatusServer, socket_path
from ied.relay.wiring import relay_wiring
from ied.runtime.daemon import Daemon
from ied.runtime.log_events import RELAY_RUNNING, RELAY_STOPPED
from ied.runtime.pacing import (
    NeighbourMarks,
    ProgressMark,
    board_path,
    fleet_clock,
    mark_path,
    model_time,
)
from ied.scl.loader import load
from ied.scl.resolve import resolve_ied
from ied.sv.stream import SV_ETHERTYPE

# Frames that need Python taken per wake-up from both rings: enough that a burst of a fault
# goes through at one wake-up, few enough (about a millisecond of flood) that the timers and
# the status socket wait no longer. Of them, GOOSE frames taken in arrival order ahead of a
# waiting sample: beyond that (a flood) the samples go first.
BUDGET = 256
GOOSE_BUDGET = 128


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("relay", help="run one relay IED from SCL")
    p.add_argument("--scl", type=Path, required=True, help="SCD or CID file")
    p.add_argument("--ied", required=True, help="IED name, e.g. R12")
    add_iface_args(p, keys=True)
    p.add_argument("--settings", type=Path, default=RELAY_SETTINGS,
                   help="setting groups and selection map, as `ied settings derive` writes "
                        "them (default: %(default)s)")
    p.add_argument("--config", type=Path, default=GRID_DESCRIPTION,
                   help="microgrid description with the protection section")
    p.add_argument("--simulation", action="store_true",
                   help="simulation mode: send and accept simulation frames")
    p.add_argument("--status-socket", type=Path, default=None,
                   help=f"Unix socket for `ied status` (default {STATUS_DIR}/<IED>.sock)")
    p.add_argument("--silent", type=_window, action="append", default=[],
                   metavar="START:END",
                   help="model seconds in which the relay is failed silent (END may be left "
                        "out: to the end); repeatable")
    p.set_defaults(func=run)


def _window(text: str) -> SilentWindow:
    try:
        return SilentWindow.parse(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def run(args: argparse.Namespace) -> int:
    wiring = relay_wiring(resolve_ied(load(args.scl), args.ied))  # SclError names the file
    groups = load_groups(args.settings, args.ied)
    protection = load_protection(args.config)
    keys = load_keys(args)
    status_path = args.status_socket or socket_path(args.ied)
    links: dict[str, RawLink] = {}

    def open_links() -> RawLink:
        """SV on a ring of its own, then GOOSE, on which the relay also sends."""
        links["sv"] = open_link(args, (SV_ETHERTYPE,))
        links["goose"] = open_link(args, (GOOSE_ETHERTYPE,))
        return links["goose"]

    # Communication runs on the fleet's clock: the simulator's holds are taken out of it.
    daemon = Daemon.open(open_links, running=RELAY_RUNNING, stopped=RELAY_STOPPED,
                         clock=fleet_clock(board_path(status_path.parent)), ied=args.ied)
    goose_link, sv_link = links["goose"], links["sv"]
    daemon.closing(sv_link.close)
    # on which sample each neighbour's status was made: its mark beside this relay's
    origins = NeighbourMarks(status_path.parent, board_path(status_path.parent))
    daemon.closing(origins.close)
    node = RelayNode(wiring, groups, protection, goose_link.mac, simulation=args.simulation,
                     keys=keys, silent=args.silent, origins=origins)

    def status() -> dict[str, Any]:
        """The node's status and what each ring's kernel side let through and dropped."""
        return {**node.status(),
                "link": {name: link.statistics() for name, link in links.items()}}

    server = StatusServer(status_path, status)
    daemon.closing(server.close)
    progress = ProgressMark(mark_path(status_path))
    daemon.closing(progress.close)
    node.gate.mark = progress.buffer  # an at-rest sample is marked in C, without Python
    # started while a grid runs (restarted by the fleet): its sample clock's whole seconds
    node.gate.model_hint = model_time(board_path(status_path.parent))

    def on_frame(frame: bytes, now: float, utc: float) -> bool:
        out = node.receive(frame, now, utc)
        if out is NOTHING:
            return False  # an at-rest sample: only the stream-loss deadline moved, later
        daemon.emit(out)
        progress.write(node.last_smp_cnt, node.status_sent)  # after its frames
        return True

    taker = node.at_rest_taker()
    gate = node.gate

    def drain(now: float) -> bool:
        """Up to BUDGET frames that need Python, at one clock reading, in the order they
        arrived on the port across the two rings (each frame's kernel stamp): a grid
        condition sent before a sample is taken before it, whichever ring woke the loop.
        After GOOSE_BUDGET GOOSE frames the samples go first, so a flood holds a sample back
        by one batch at most. At-rest samples are taken in C on the way out of the ring and
        do not count. What is left keeps a ring readable: the loop comes back after its
        other work."""
        gate.now, gate.utc = now, daemon.utc()
        changed = False
        goose_taken = 0
        for _ in range(BUDGET):
            if goose_taken < GOOSE_BUDGET:
                # the samples that came before the GOOSE frame waiting, or before now
                got = sv_link.recv_before(goose_link, taker)
                if got is True:
                    got, goose_taken = goose_link.recv(0), goose_taken + 1
            else:
                got = sv_link.recv_absorbing(taker)
            if got is None:
                break
            changed = on_frame(got, now, gate.utc) or changed
        return changed

    daemon.loop.add_reader(sv_link.fileno(), drain)
    daemon.loop.add_reader(server.sock.fileno(), server.serve)
    return daemon.run(
        node, reader=drain,
        running={"iface": args.iface, "neighbours": sorted(wiring.roles.names),
                 "group": node.machine.active_group.number, "status_socket": str(server.path),
                 "authenticated": node.authenticated()},
        stopped=lambda _: {"counters": node.status()["counters"],
                           "neighbour_statuses_late": node.inbox.late})
