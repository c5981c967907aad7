"""A GOOSE flood at one relay: how much of it `ied relay` takes, what its kernel drops, the
relay's CPU and memory, and whether its merging unit's stream survives, against the
50,000 frames/s of issue 12.

R12 runs as a daemon in a lab namespace with the shipped SCD and settings. The bench
process stands in for its merging unit (R12's SV stream at 1000 samples/s, on the wall
clock: no simulator paces it, so a sample that waits longer than the stream-loss timeout
shows as `stream-lost`). A flooder host (`ied.bench.flooder`) sends three frames in turn
on the multicast group and APPID of R21's status, which only R12's port receives: R21's
accepted frame replayed (a duplicate), a frame of a control block R12 does not subscribe
to, and that frame truncated. The relay's figures are differences of its status counters
and of /proc over the flood.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from ied.bench.figures import Figure
from ied.bench.relay import start_relay, why_not_here
from ied.config_paths import CHECKOUT, MICROGRID_SCD, RELAY_SETTINGS
from ied.fleet.lab import Lab, wait_until
from ied.fleet.run import wait_for_event
from ied.fleet.usage import rejected, rss_kib, session_cpu_seconds
from ied.goose.publisher import GoosePublisher
from ied.link.raw import RawLink
from ied.relay.node import status_data
from ied.relay.status import query
from ied.relay.wiring import relay_wiring
from ied.runtime.log_events import RELAY_RUNNING
from ied.scl.loader import load
from ied.scl.resolve import resolve_ied
from ied.supervision import Kind, Reason
from ied.sv.publisher import SvPublisher
from ied.sv.stream import SvStreamConfig

TARGET = 50_000         # frames/s at one relay (issue 12)
RATE = 80_000           # frames/s asked of the flooder: it may fall behind on a busy host
SAMPLE_RATE = 1000      # R12's merging unit here
RSS_LIMIT_KIB = 8 * 1024
START_TIMEOUT = 60.0
POLL_INTERVAL = 0.05    # s between status queries while waiting on R12's counters
SAMPLE = f"{Kind.ACCEPTED}:{Reason.SAMPLE}"
NAMES = ("GOOSE flood sent", "GOOSE flood taken by the relay", "GOOSE flood dropped by the "
         "relay's kernel", "relay CPU during the flood", "relay RSS growth during the flood",
         "SV stream kept through the flood")


def flood_fate(before: dict[str, Any], after: dict[str, Any]) -> tuple[int, int]:
    """GOOSE frames R12 rejected and its kernel dropped (GOOSE ring full) between two of
    its statuses: where each flood frame ends."""
    return (rejected(after["counters"]["goose"]) - rejected(before["counters"]["goose"]),
            after["link"]["goose"]["drops"] - before["link"]["goose"]["drops"])


@dataclass(frozen=True)
class Flood:
    sent: int
    seconds: float
    taken: int          # rejected by the relay
    dropped: int        # dropped by its kernel (GOOSE ring full)
    cpu_cores: float
    rss_growth_kib: int
    streams_lost: int
    samples: int        # SV samples the relay accepted during the flood
    samples_sent: int   # by the merging unit meanwhile
    sv_dropped: int     # by the relay's kernel (SV ring full)


class _MergingUnit:
    """R12's merging unit at rest, from a thread, at SAMPLE_RATE on the wall clock."""

    def __init__(self, link: RawLink, stream: SvStreamConfig) -> None:
        self.link = link
        self.mu = SvPublisher(replace(stream, smp_rate=SAMPLE_RATE), link.mac,
                              announce_rate=True)
        self.zeros = (0,) * stream.num_channels
        self.sent = 0
        self.stop = threading.Event()
        self.thread = threading.Thread(target=self._run, daemon=True)

    def _run(self) -> None:
        due = time.monotonic()
        while not self.stop.is_set():
            frame = self.mu.sample(self.zeros)
            if frame is not None:
                self.link.send(frame)
                self.sent += 1
            due += 1 / SAMPLE_RATE
            time.sleep(max(0.0, due - time.monotonic()))


def measure(seconds: float, progress: Callable[[str], None]) -> Flood:
    scd = MICROGRID_SCD.find()
    doc = load(scd)
    r12 = relay_wiring(resolve_ied(doc, "R12"))
    r21 = relay_wiring(resolve_ied(doc, "R21")).status
    logs = Path(tempfile.mkdtemp(prefix="ied-bench-flood-"))
    sock = logs / "R12.sock"
    with Lab("benchfld") as lab:
        mu_host, r12_host, flooder = (lab.add_host(n) for n in ("mu", "R12", "flooder"))
        for group in r12.multicast_groups():
            lab.add_mdb(r12_host, group)
        proc = start_relay(r12_host, "R12", scd, RELAY_SETTINGS.find(), logs)
        wait_for_event(logs / "R12.jsonl", RELAY_RUNNING, proc, START_TIMEOUT)
        mu = _MergingUnit(mu_host.socket(), r12.measurement.stream)
        mu.thread.start()
        try:
            status = status_data((False, 0, False, 1, 1))
            captured = GoosePublisher(r21, flooder.mac, min_tal=60.0).change(
                status, time.monotonic(), time.time())
            stranger = GoosePublisher(replace(r21, gocb_ref="R99PROT/LLN0$GO$gcbStatus"),
                                      flooder.mac).change(status, 0.0, time.time())
            flooder.socket().send(captured)  # R21's state, accepted: its copies are duplicates

            def heard(reply: dict[str, Any]) -> bool:
                return (reply["counters"]["sv"].get(SAMPLE, 0) >= SAMPLE_RATE
                        and r21.gocb_ref not in reply["unheard_streams"])

            wait_until(lambda: heard(query(sock)), "R12 hearing its merging unit and R21",
                       START_TIMEOUT, POLL_INTERVAL)
            before = query(sock)
            progress(f"flood: R12 running (log in {logs}); {RATE} frames/s for {seconds:g} s")
            pid = proc.pid
            cpu, rss, start = session_cpu_seconds([pid])[pid], rss_kib(pid), time.monotonic()
            samples_before = mu.sent
            flood = flooder.popen(
                [sys.executable, "-m", "ied.bench.flooder", "--iface", "eth0", "--rate",
                 str(RATE), "--seconds", str(seconds),
                 *(f.hex() for f in (captured, stranger, stranger[:-8]))],
                cwd=CHECKOUT, stdout=subprocess.PIPE)
            out, _ = flood.communicate(timeout=seconds + START_TIMEOUT)
            sent = json.loads(out.splitlines()[-1])
            wait_until(lambda: sum(flood_fate(before, query(sock))) >= sent["frames"],
                       "R12 accounting for every flood frame (its ring emptied)",
                       START_TIMEOUT, POLL_INTERVAL)
            after = query(sock)
            wall = time.monotonic() - start
            samples_sent = mu.sent - samples_before
            cores = (session_cpu_seconds([pid])[pid] - cpu) / wall
            growth = rss_kib(pid) - rss
        finally:
            mu.stop.set()
            mu.thread.join(timeout=5)
    lost = f"{Kind.STALE}:{Reason.STREAM_LOST}"
    sv_before, sv_after = before["counters"]["sv"], after["counters"]["sv"]
    taken, dropped = flood_fate(before, after)
    return Flood(sent=sent["frames"], seconds=sent["seconds"], taken=taken, dropped=dropped,
                 cpu_cores=cores, rss_growth_kib=growth,
                 streams_lost=sv_after.get(lost, 0) - sv_before.get(lost, 0),
                 samples=sv_after.get(SAMPLE, 0) - sv_before.get(SAMPLE, 0),
                 samples_sent=samples_sent,
                 sv_dropped=after["link"]["sv"]["drops"] - before["link"]["sv"]["drops"])


def figures(flood: Flood) -> list[Figure]:
    rate = flood.sent / flood.seconds
    detail = (f"{flood.sent} frames in {flood.seconds:.2f} s (duplicates of R21's status, an "
              "unsubscribed control block, a truncated frame, in turn) to R12's group; "
              f"R12 rejected {flood.taken}, its kernel dropped {flood.dropped}; "
              f"meanwhile its merging unit sent {flood.samples_sent} samples (at "
              f"{SAMPLE_RATE}/s when the host lets it), R12 accepted {flood.samples}, its SV "
              f"ring dropped {flood.sv_dropped}")
    kept = flood.streams_lost == 0
    return [
        Figure(NAMES[0], rate, "frames/s", target=f">= {TARGET} frames/s",
               met=rate >= TARGET, detail=detail),
        Figure(NAMES[1], flood.taken / flood.seconds, "frames/s", reference="sent",
               reference_value=rate, ratio=flood.taken / flood.sent, detail=detail),
        Figure(NAMES[2], flood.dropped / flood.seconds, "frames/s", reference="sent",
               reference_value=rate, ratio=flood.dropped / flood.sent, detail=detail),
        Figure(NAMES[3], flood.cpu_cores, "cores", target="<= 1 core",
               met=flood.cpu_cores <= 1.0, detail="utime + stime over the flood"),
        Figure(NAMES[4], flood.rss_growth_kib, "KiB", target=f"<= {RSS_LIMIT_KIB} KiB",
               met=flood.rss_growth_kib <= RSS_LIMIT_KIB, detail="VmRSS after - before"),
        Figure(NAMES[5], 1.0 if kept else 0.0, "yes (1) / no (0)",
               target="no stream-lost", met=kept,
               detail=f"stream-lost {flood.streams_lost} times (also when the merging unit "
                      f"itself was held up 50 ms); {detail}"),
    ]


def run(quick: bool, progress: Callable[[str], None] = lambda _: None) -> list[Figure]:
    if why := why_not_here():
        return [Figure(name, None, "", detail=f"not measured: {why}") for name in NAMES]
    return figures(measure(2.0 if quick else 10.0, progress))
