"""Shared pieces of the interop tests: running `ied` commands inside lab hosts and comparing
our JSON shapes with what third-party peers report."""

from __future__ import annotations

import subprocess
import sys
import time
from datetime import datetime
from pathlib import Path
from typing import Any

from ied.data import UtcTime
from ied.fleet.lab import Capture, Host
from ied.goose.stream import GOOSE_ETHERTYPE
from ied.link.pcap import PcapError, read_pcap
from ied.sv.stream import SV_ETHERTYPE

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


def libiec_ms(t: UtcTime) -> int:
    """A UtcTime in ms the way libiec61850 reads it (MmsValue_getUtcTimeInMs): the fraction
    divided by 16777, not by 2^24/1000, so it reads up to 0.013 ms late, and 0.65 % of all
    fractions land in the next millisecond."""
    return t.seconds * 1000 + t.fraction // 16777


def values_with_ms(values: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Our allData JSON with utc-time in ms, the form the libiec61850 peer reports."""
    return [{"type": v["type"], "value": iso_ms(v["value"])} if v["type"] == "utc-time" else v
            for v in values]


def frames_of(capture: Path, ethertypes: tuple[int, ...] = (GOOSE_ETHERTYPE,)) -> list[bytes]:
    """The frames of a capture with one of these EtherTypes, tagged or not, in order (the
    bridge adds the odd IGMP report of its own)."""
    out = []
    for packet in read_pcap(capture):
        data = packet.data
        offset = 16 if data[12:14] == b"\x81\x00" else 12
        if int.from_bytes(data[offset : offset + 2], "big") in ethertypes:
            out.append(data)
    return out


def stop_after(capture: Capture, count: int,
               ethertypes: tuple[int, ...] = (GOOSE_ETHERTYPE, SV_ETHERTYPE)) -> list[bytes]:
    """Stop the capture once its file holds `count` GOOSE/SV frames (the lab's wait_for
    counts every packet, IGMP included); return those frames."""
    deadline = time.monotonic() + TIMEOUT
    while True:
        try:
            if len(frames_of(capture.path, ethertypes)) >= count:
                break
        except PcapError:
            pass  # the last record is still being written
        assert time.monotonic() < deadline, f"fewer than {count} frames on the bridge"
        time.sleep(0.01)  # polling a file: nothing to wait on
    stats = capture.stop()
    assert stats.captured == stats.received, f"tcpdump lost frames at stop: {stats}"
    return frames_of(capture.path, ethertypes)
