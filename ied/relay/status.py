"""A running relay's read-only status over a Unix socket: the server the relay daemon
runs, and the client `ied status`, `ied top`, the fleet runner and the benches use.

The socket answers every connection with one JSON object and closes it. The sockets of a
fleet share one folder (`IED_RUN_DIR`, default /run/ied; a tmpfs volume under compose),
beside the pacing files (docs/pacing.md).
"""

from __future__ import annotations

import contextlib
import json
import os
import socket
from collections.abc import Callable
from pathlib import Path
from typing import Any

STATUS_DIR = Path(os.environ.get("IED_RUN_DIR", "/run/ied"))
SUFFIX = ".sock"


def socket_path(ied: str, run_dir: Path = STATUS_DIR) -> Path:
    return run_dir / f"{ied}{SUFFIX}"


class StatusServer:
    """Answers every connection with one JSON status object, then closes it."""

    def __init__(self, path: Path, status: Callable[[], dict[str, Any]]) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        with contextlib.suppress(FileNotFoundError):
            path.unlink()
        self.path = path
        self.status = status
        self.sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        self.sock.bind(str(path))
        self.sock.listen(4)
        self.sock.setblocking(False)

    def serve(self, now: float) -> None:
        with contextlib.suppress(BlockingIOError):
            conn, _ = self.sock.accept()
            with conn:
                conn.setblocking(True)
                conn.sendall(json.dumps(self.status()).encode() + b"\n")

    def close(self) -> None:
        self.sock.close()
        with contextlib.suppress(FileNotFoundError):
            self.path.unlink()


def query(path: Path, timeout: float = 2.0) -> dict[str, Any]:
    """One relay's status; OSError when it does not answer, ValueError for a bad reply."""
    with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as sock:
        sock.settimeout(timeout)
        sock.connect(str(path))
        data = b""
        while chunk := sock.recv(65536):
            data += chunk
    reply = json.loads(data)
    if not isinstance(reply, dict):
        raise ValueError("the status reply is not a JSON object")
    return reply
