"""`ied bench`: codec speed, GOOSE latency over veth, fuzz throughput, relay decision latency,
the grid model's speed, the cost of IEC 62351-6 authentication per hop, a relay under a
GOOSE flood and the whole fleet against real time, each figure against a reference measured
in the same run, with its target and whether it is met.

Figures go to stdout (text, or one JSON object per line with --json); progress goes to
stderr. Frames are sent only inside lab namespaces the bench creates and removes again.
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
from collections.abc import Callable

from ied.bench import codec, fleet, flood, fuzz, latency, model, relay, security
from ied.bench.figures import Figure, render_text
from ied.commands.common import emit

PARTS = ("codec", "latency", "fuzz", "relay", "model", "security", "flood", "fleet")


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("bench", help="benchmark codec, latency and fuzzing against "
                                            "references measured in the same run")
    p.add_argument("--json", action="store_true", help="one JSON object per figure")
    p.add_argument("--quick", action="store_true", help="a short run (smoke tests, CI)")
    p.add_argument("--only", choices=PARTS, action="append",
                   help="run only this part (repeatable); default: all")
    p.add_argument("part", nargs="?", choices=PARTS,
                   help="one part, e.g. `ied bench relay` (the same as --only relay)")
    p.set_defaults(func=run)


def _progress(message: str) -> None:
    print(f"ied bench: {message}", file=sys.stderr, flush=True)


def run(args: argparse.Namespace) -> int:
    load = ", ".join(f"{x:.2f}" for x in os.getloadavg())
    _progress(f"{'quick' if args.quick else 'full'} run; {os.cpu_count()} CPUs, load average "
              f"{load}, Python {platform.python_version()}")
    parts: dict[str, Callable[[], list[Figure]]] = {
        "codec": lambda: codec.run(args.quick),
        "latency": lambda: latency.run(args.quick, _progress),
        "fuzz": lambda: fuzz.run(args.quick, _progress),
        "relay": lambda: relay.run(args.quick, _progress),
        "model": lambda: model.run(args.quick),
        "security": lambda: security.run(args.quick),
        "flood": lambda: flood.run(args.quick, _progress),
        "fleet": lambda: fleet.run(args.quick, _progress),
    }
    figures: list[Figure] = []
    for name in dict.fromkeys(args.only or ([args.part] if args.part else PARTS)):
        _progress(f"{name} ...")  # so that a failure's one line follows the part's name
        figures += parts[name]()
    if args.json:
        for figure in figures:
            emit(figure.as_json())
    else:
        print(render_text(figures))
    return 0
