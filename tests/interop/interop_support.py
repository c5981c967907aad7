"""Shared pieces of the interop tests: running `ied` commands inside lab hosts and comparing
our JSON shapes with what third-party peers report."""

from __future__ import annotations

import subprocess
import sys
from datetime import datetime
from pathlib import Path
from typing import Any

from ied.fleet.lab import Host
from ied.goose.stream import GOOSE_ETHERTYPE
from ied.link.pcap import read_pcap

REPO = Path(__file__).resolve().parents[2]
TIMEOUT = 20.0  # s for any one step; generous for a loaded 2-core machine

# Every Data type `ied publish --values` takes; --vary toggles/steps the first five.
ALL_VALUES = ("bool:true,int:-5,uint:70000,float:0.5,double:1.25,string:abc,octets:00a5ff,"
              "bits:0110,utc:2024-01-01T00:00:00.25Z")


def ied(host: Host, *args: str, stderr: Any = subprocess.PIPE) -> subprocess.Popen[bytes]:
    """`python -m ied ARGS` inside a lab host, from the repository root."""
    return host.popen([sys.executable, "-m", "ied", *args], cwd=REPO,
                      stdout=subprocess.PIPE, stderr=stderr)


def finish(proc: subprocess.Popen[bytes], what: str) -> str:
    """Wait for a command to exit 0 and return its stdout."""
    try:
        out, err = proc.communicate(timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, err = proc.communicate()
        raise AssertionError(f"{what} did not finish in {TIMEOUT:g} s: {err!r}") from None
    assert proc.returncode == 0, f"{what} exited {proc.returncode}: {err!r}"
    return out.decode()


def iso_ms(text: str) -> int:
    """ISO 8601 UTC with microseconds -> whole milliseconds since the epoch, truncated as
    libiec61850 truncates the 24-bit fraction."""
    stamp = datetime.fromisoformat(text.replace("Z", "+00:00"))
    return int(stamp.timestamp()) * 1000 + stamp.microsecond // 1000


def values_with_ms(values: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Our allData JSON with utc-time in ms, the form the libiec61850 peer reports."""
    return [{"type": v["type"], "value": iso_ms(v["value"])} if v["type"] == "utc-time" else v
            for v in values]


def goose_frames(capture: Path) -> list[bytes]:
    """The GOOSE frames of a capture, tagged or not, in order."""
    out = []
    for packet in read_pcap(capture):
        data = packet.data
        offset = 16 if data[12:14] == b"\x81\x00" else 12
        if int.from_bytes(data[offset : offset + 2], "big") == GOOSE_ETHERTYPE:
            out.append(data)
    return out
