"""A GOOSE flood at a live `ied relay`: R12 in its own namespace, paced by the grid stand-in,
while a host of the lab sends it 80,000 frames/s (at least 50,000 measured at the sender) on
the multicast group and APPID of R21's status, which only R12's port receives. The flood is
three frames in turn: R21's last accepted frame replayed (a duplicate), a frame of a control
block R12 does not subscribe to, and a truncated frame. Through it, R21 picks up and an L12
fault comes: R12 must trip by rule 1 as without the flood, keep its merging unit's stream,
and stay within a core and a few MiB of memory, with the flood in its counters."""

from __future__ import annotations

import json
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass, replace
from pathlib import Path

import pytest

from ied.bench.flood import RATE, RSS_LIMIT_KIB, TARGET, flood_fate
from ied.fleet.lab import Host, Lab
from ied.fleet.usage import rss_kib, session_cpu_seconds
from ied.goose.publisher import GoosePublisher
from ied.link.raw import RawLink
from ied.scl.loader import load
from ied.supervision import Kind, Reason
from tests.commands.test_relay import TIMEOUT, Daemon, GridStandIn, lone_r12, wait_healthy
from tests.relay.peers import SCD, status, wiring_of

pytestmark = [pytest.mark.netns]

SECONDS = 60.0      # at most: the test stops the flood once R12 has decided
BEFORE_FAULT = 100_000  # flood frames R12 rejects before R21 picks up: 2-3 s of flood
TAL = 30.0          # R21's frames here stay fresh for the whole test


@dataclass
class Site:
    r12: Daemon
    grid: GridStandIn
    pickups: dict[str, float]
    r21: GoosePublisher
    r21_link: RawLink
    flooder: Host
    flood: list[bytes]


@pytest.fixture
def site(lab: Lab, tmp_path: Path) -> Iterator[Site]:
    r21 = wiring_of(load(SCD), "R21").status
    with lone_r12(lab, tmp_path) as (r12, grid, pickups):
        r21_host, flooder = lab.add_host("r21"), lab.add_host("flooder")
        publisher = GoosePublisher(r21, r21_host.mac, min_tal=TAL)
        link = r21_host.socket()
        captured = publisher.change(status(False), time.monotonic(), time.time())
        link.send(captured)
        wait_healthy(r12, lambda s: r21.gocb_ref not in s["unheard_streams"], "R21 heard")
        stranger = GoosePublisher(replace(r21, gocb_ref="R99PROT/LLN0$GO$gcbStatus"),
                                  flooder.mac)
        flood = [captured, stranger.change(status(False), 0.0, time.time()), captured[:-8]]
        yield Site(r12, grid, pickups, publisher, link, flooder, flood)


def test_a_goose_flood_leaves_the_sv_stream_and_the_rule_1_trip(site: Site) -> None:
    pid = site.r12.proc.pid
    before = wait_healthy(site.r12, lambda s: True, "a status")
    cpu, rss, start = session_cpu_seconds([pid])[pid], rss_kib(pid), time.monotonic()
    proc = site.flooder.popen(
        [sys.executable, "-m", "ied.bench.flooder", "--iface", site.flooder.iface,
         "--rate", str(RATE), "--seconds", str(SECONDS), *(f.hex() for f in site.flood)],
        stdout=subprocess.PIPE)

    wait_healthy(site.r12, lambda s: flood_fate(before, s)[0] > BEFORE_FAULT,
                 "the flood counted")
    # R21 picks up: its new state and retransmissions, as its publisher sends them, until
    # R12 has it through the flood; then the fault on L12.
    site.r21_link.send(site.r21.change(status(True), time.monotonic(), time.time()))
    deadline = time.monotonic() + TIMEOUT
    while "R21" not in wait_healthy(site.r12, lambda s: True, "a status")["neighbours_picked_up"]:
        assert time.monotonic() < deadline, "R21's pickup never reached R12"
        time.sleep(max(0.0, site.r21.next_deadline() - time.monotonic()))
        site.r21_link.send_all(site.r21.poll(time.monotonic()))
    site.grid.fault({"R12": 3 * site.pickups["R12"]}, {"R12": {"R12"}})
    trip = site.r12.wait_for(lambda r: r.get("decision") == "Trip", "a trip")
    assert trip["rule"] == 1, trip
    during = wait_healthy(site.r12, lambda s: True, "a status")
    assert proc.poll() is None, "the flood ended before the fault was decided"
    proc.terminate()
    out, _ = proc.communicate(timeout=TIMEOUT)
    cpu = (session_cpu_seconds([pid])[pid] - cpu) / (time.monotonic() - start)
    rss = rss_kib(pid) - rss
    flooded = json.loads(out.splitlines()[-1])
    assert flooded["frames"] / flooded["seconds"] >= TARGET, flooded
    # Every flood frame was either rejected by R12 or dropped by its kernel, once R12 has
    # emptied its ring.
    sent = flooded["frames"]
    after = wait_healthy(site.r12, lambda s: sum(flood_fate(before, s)) >= sent,
                         "every flood frame rejected or dropped")
    goose, sv = after["counters"]["goose"], after["counters"]["sv"]
    # The replayed frame is a duplicate until R21's pickup, a replay (older stNum) after.
    for reason in (Reason.DUPLICATE, Reason.REPLAY, Reason.NOT_SUBSCRIBED):
        assert goose[f"{Kind.REJECTED}:{reason}"] > 0, goose
    assert f"{Kind.STALE}:{Reason.STREAM_LOST}" not in sv, sv
    assert f"{Kind.STALE}:{Reason.TAL_EXPIRED}" not in goose, goose
    assert after["link"]["sv"]["drops"] == 0, after["link"]
    # The merging unit's samples kept coming through the flood: R12's clock moved on.
    assert during["sample_time_s"] > before["sample_time_s"], (before, during)
    assert cpu <= 1.0, f"R12 used {cpu:.2f} cores during the flood"
    assert rss <= RSS_LIMIT_KIB, f"R12's RSS grew by {rss} KiB during the flood"
