"""`ied status R12`: the read-only status of a running relay, from its Unix socket."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from ied.errors import UsageError
from ied.relay.status import STATUS_DIR, query, socket_path


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("status", help="query a running relay's status")
    p.add_argument("ied", help="IED name, e.g. R12")
    p.add_argument("--socket", type=Path, default=None,
                   help=f"status socket (default {STATUS_DIR}/<IED>.sock)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    path = args.socket or socket_path(args.ied)
    try:
        status = query(path)
    except (FileNotFoundError, ConnectionRefusedError):
        raise UsageError(f"{args.ied} is not running (no status socket at {path})") from None
    except (OSError, ValueError) as exc:
        raise UsageError(f"{args.ied}: status query failed: {exc}") from None
    print(json.dumps(status, indent=2))
    return 0
