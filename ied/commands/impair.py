"""`ied impair`: the impairment stage between hosts and a bridge, where the kernel has no
netem. `ied fleet --impair` starts it in the lab's bridge namespace; run by hand it needs
the veth ends made for it (ied.fleet.lab: `Lab.add_host(name, impaired=True)`).

    ied impair --port R12=h2-R12:f2-R12 [--port ...] --spec loss=20%,jitter_ms=5 --seed 1

It logs "impairment running" once its sockets are open, and at SIGTERM "impairment
stopped" with what it did per port and direction (ied.link.impairment.ImpairmentCounters).
"""

from __future__ import annotations

import argparse
import re

from ied.errors import UsageError
from ied.link.impairment import parse_spec
from ied.link.raw import RawLink
from ied.runtime.forwarder import Forwarder, ImpairedPort
from ied.runtime.log_events import IMPAIRMENT_RUNNING, IMPAIRMENT_STOPPED
from ied.runtime.logging import configure, get_logger
from ied.runtime.loop import Loop

_PORT = re.compile(r"([A-Za-z0-9_.-]+)=([^:=\s/]{1,15}):([^:=\s/]{1,15})")


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("impair", help="forward frames between veth ends, impaired")
    p.add_argument("--port", action="append", required=True, metavar="NAME=HOST_END:BRIDGE_END",
                   help="an impaired port: the interface towards the host and the one "
                        "towards the bridge (repeat per port)")
    p.add_argument("--spec", required=True,
                   help="loss=20%%,duplicate=5%%,reorder=25%%,delay_ms=0,jitter_ms=5,"
                        "direction=both,sv=0")
    p.add_argument("--seed", type=int, default=1)
    p.set_defaults(func=run)


def parse_ports(values: list[str]) -> list[ImpairedPort]:
    ports = []
    for value in values:
        found = _PORT.fullmatch(value)
        if found is None:
            raise UsageError(f"--port {value!r}: use NAME=HOST_END:BRIDGE_END")
        ports.append(ImpairedPort(*found.groups()))
    if len({p.name for p in ports}) != len(ports):
        raise UsageError("--port: each name once")
    return ports


def run(args: argparse.Namespace) -> int:
    ports = parse_ports(args.port)
    try:
        spec = parse_spec(args.spec)
    except ValueError as exc:
        raise UsageError(f"--spec: {exc}") from None
    configure()
    log = get_logger()
    loop = Loop()
    loop.install_signal_handlers()
    forwarder = Forwarder(loop, ports, spec, args.seed, RawLink)
    log.info(IMPAIRMENT_RUNNING, ports=[p.name for p in ports], spec=spec.text(),
             seed=args.seed)
    try:
        loop.run()
    finally:
        forwarder.close()
        log.info(IMPAIRMENT_STOPPED, counters={
            port: {d: c.as_dict() for d, c in by_direction.items()}
            for port, by_direction in forwarder.counters().items()})
    return 0
