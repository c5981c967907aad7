"""`ied status R12`: the read-only status of a running relay, from its Unix socket."""

from __future__ import annotations

import argparse
import json
import socket
from pathlib import Path

from ied.cli import UsageError
from ied.commands.relay import STATUS_DIR


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("status", help="query a running relay's status")
    p.add_argument("ied", help="IED name, e.g. R12")
    p.add_argument("--socket", type=Path, default=None,
                   help=f"status socket (default {STATUS_DIR}/<IED>.sock)")
    p.set_defaults(func=run)


def query(path: Path, timeout: float = 2.0) -> dict[str, object]:
    with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as sock:
        sock.settimeout(timeout)
        sock.connect(str(path))
        data = b""
        while chunk := sock.recv(65536):
            data += chunk
    return json.loads(data)


def run(args: argparse.Namespace) -> int:
    path = args.socket or STATUS_DIR / f"{args.ied}.sock"
    try:
        status = query(path)
    except (FileNotFoundError, ConnectionRefusedError):
        raise UsageError(f"{args.ied} is not running (no status socket at {path})") from None
    except (OSError, ValueError) as exc:
        raise UsageError(f"{args.ied}: status query failed: {exc}") from None
    print(json.dumps(status, indent=2))
    return 0
