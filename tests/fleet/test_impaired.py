"""The impairment stage in a lab: GOOSE through `ied impair` both ways with its tag kept,
Sampled Values past it in the kernel, the bridge port's multicast entries still deciding
who hears what, and counters that say what it did."""

from __future__ import annotations

from pathlib import Path

import pytest

from ied.fleet.impaired import ImpairmentStage
from ied.fleet.lab import Host, Lab
from ied.fleet.run import impairment_counters, wait_for_event
from ied.link.impairment import ImpairmentSpec
from ied.link.raw import RawLink
from ied.runtime.log_events import IMPAIRMENT_RUNNING

pytestmark = pytest.mark.netns

GOOSE_GROUP = bytes.fromhex("010ccd010001")
OTHER_GOOSE_GROUP = bytes.fromhex("010ccd010002")
SV_GROUP = bytes.fromhex("010ccd040001")
TAG = bytes.fromhex("8100800a")  # priority 4, VLAN 10, as the SCD's streams


def frame(dst: bytes, src: bytes, ethertype: int, n: int) -> bytes:
    return dst + src + TAG + ethertype.to_bytes(2, "big") + n.to_bytes(4, "big").ljust(46, b"\0")


def received(link: RawLink, want: int) -> list[bytes]:
    """Frames until `want` have come or the link stays quiet for 0.5 s."""
    got: list[bytes] = []
    while len(got) < want and (f := link.recv(0.5)) is not None:
        got.append(f)
    return got


def start(lab: Lab, hosts: list[Host], spec: ImpairmentSpec, tmp_path: Path) -> ImpairmentStage:
    stage = ImpairmentStage(lab, hosts, spec, seed=1, log=tmp_path / "impair.jsonl")
    wait_for_event(stage.log, IMPAIRMENT_RUNNING, stage.proc, timeout=30)
    return stage


def test_goose_crosses_the_stage_both_ways_and_sv_passes_in_the_kernel(
        lab: Lab, tmp_path: Path) -> None:
    relay, grid = lab.add_host("R12", impaired=True), lab.add_host("GRID")
    lab.add_mdb(relay, GOOSE_GROUP)
    lab.add_mdb(relay, SV_GROUP)
    lab.add_mdb(grid, OTHER_GOOSE_GROUP)
    at_relay, at_grid = relay.socket(), grid.socket()
    stage = start(lab, [relay], ImpairmentSpec(jitter_ms=2), tmp_path)
    to_relay = [frame(GOOSE_GROUP, grid.mac, 0x88B8, n) for n in range(20)]
    to_relay += [frame(SV_GROUP, grid.mac, 0x88BA, n) for n in range(50)]
    to_relay.append(frame(OTHER_GOOSE_GROUP, grid.mac, 0x88B8, 99))  # not on R12's port
    from_relay = [frame(OTHER_GOOSE_GROUP, relay.mac, 0x88B8, n) for n in range(20)]
    at_grid.send_all(to_relay)
    at_relay.send_all(from_relay)
    assert sorted(received(at_relay, 71)) == sorted(to_relay[:-1])
    assert sorted(received(at_grid, 20)) == sorted(from_relay)
    stage.stop()
    counters = impairment_counters(stage.log)
    assert counters["R12"]["to-host"]["offered"] == 20  # GOOSE only: SV went past
    assert counters["R12"]["from-host"]["offered"] == 20
    assert counters["R12"]["to-host"]["delayed"] > 0


def test_lost_goose_is_lost_and_the_sv_stream_is_not_touched(lab: Lab, tmp_path: Path) -> None:
    relay, grid = lab.add_host("R21", impaired=True), lab.add_host("GRID")
    lab.add_mdb(relay, GOOSE_GROUP)
    lab.add_mdb(relay, SV_GROUP)
    at_relay, at_grid = relay.socket(), grid.socket()
    stage = start(lab, [relay], ImpairmentSpec(loss=1.0, direction="to-host"), tmp_path)
    sv = [frame(SV_GROUP, grid.mac, 0x88BA, n) for n in range(30)]
    at_grid.send_all([frame(GOOSE_GROUP, grid.mac, 0x88B8, n) for n in range(10)] + sv)
    assert received(at_relay, 40) == sv
    stage.stop()
    counters = impairment_counters(stage.log)
    assert counters["R21"]["to-host"]["lost"] == 10
    assert counters["R21"]["from-host"]["lost"] == 0
