"""The impairment stage in a lab: GOOSE through `ied impair` both ways with its tag kept,
Sampled Values past it in the kernel, the bridge port's multicast entries still deciding
who hears what, and counters that say what it did. Then the R12 neighbourhood through the
L12, L23 and L23-with-R23-silent scenarios with every IED's port impaired at once (20 %
loss, 5 % duplication, 25 % reordering, 0-5 ms jitter on the frames each IED receives):
the decisions are the unimpaired ones (the scenario's `expect`, or the in-memory fleet's
run of the neighbourhood), and the report counts what the impairment did."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from ied.fleet.decisions import outcome
from ied.fleet.impaired import ImpairmentPlan, ImpairmentStage
from ied.fleet.lab import Host, Lab
from ied.fleet.run import read_log
from ied.grid.scenario import load_scenario
from ied.grid.topology import Grid, load_grid
from ied.link.impairment import ImpairmentSpec, parse_spec
from ied.link.raw import RawLink
from ied.protection.groups import SettingGroups
from ied.runtime.log_events import GRID_RUNNING
from ied.scl.model import SclDocument

from .conftest import run as run_in_memory

pytestmark = pytest.mark.netns

REPO = Path(__file__).resolve().parents[2]
NEIGHBOURHOOD = "R12,R21,R23,R24,R25,R32,R42,R52"
# The impairments together. A frame crosses its sender's port (from-host) and each
# receiver's (to-host): impairing to-host gives every receiver these rates end to end.
IMPAIRMENT = "loss=20%,duplicate=5%,reorder=25%,jitter_ms=5,direction=to-host"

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
    return ImpairmentStage(lab, hosts, spec, seed=1, log=tmp_path / "impair.jsonl", timeout=30)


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
    counters = stage.counters()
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
    counters = stage.counters()
    assert counters["R21"]["to-host"]["lost"] == 10
    assert counters["R21"]["from-host"]["lost"] == 0


def impaired_fleet(tmp_path: Path, scenario: str, *extra: str
                   ) -> tuple[dict[str, list[dict[str, Any]]], str]:
    out = tmp_path / "out"
    done = subprocess.run(
        [sys.executable, "-m", "ied", "fleet", "--relays", NEIGHBOURHOOD,
         "--scenario", str(REPO / "configs" / "scenarios" / f"{scenario}.yaml"),
         "--impair", IMPAIRMENT, "--out", str(out), *extra],
        cwd=REPO, capture_output=True, text=True, timeout=300, check=False)
    assert done.returncode == 0, done.stderr
    return {p.stem: read_log(p) for p in (out / "logs").glob("*.jsonl")}, \
        (out / "report.md").read_text()


def decided(logs: dict[str, list[dict[str, Any]]]) -> tuple[dict[str, int], frozenset[str]]:
    return outcome(logs, "GRID")


def assert_impaired(logs: dict[str, list[dict[str, Any]]], report: str) -> None:
    """The stage did lose, duplicate, reorder and delay, within 5 ms, GOOSE only; and the
    report says so, with what the subscribers counted."""
    stopped = next(r for r in logs["impairment"] if r.get("event") == "impairment stopped")
    running = next(r for r in logs["GRID"] if r.get("event") == GRID_RUNNING)
    # the grid waits for a status the stage may hold 5 ms, not the healthy network's 200 ms
    assert running["status_wait_ms"] == ImpairmentPlan(parse_spec(IMPAIRMENT)).status_wait_ms()
    assert running["status_wait_ms"] == 25
    ports = stopped["counters"]
    assert set(ports) == set(logs) - {"impairment"}  # every IED that ran, the grid too
    to_host = [by_direction["to-host"] for by_direction in ports.values()]
    offered = sum(c["offered"] for c in to_host)
    assert 0.15 < sum(c["lost"] for c in to_host) / offered < 0.25
    assert sum(c["duplicated"] for c in to_host) > 0 and sum(c["reordered"] for c in to_host) > 0
    assert 0 < max(c["delay_ms_max"] for c in to_host) <= 5.0
    assert all(by_direction["from-host"]["lost"] == 0 for by_direction in ports.values())
    assert "## Impaired network" in report and "GOOSE only" in report
    assert "| rejected:duplicate |" in report


@pytest.mark.parametrize("scenario", ["l12-pole-pole", "l23-pole-pole"])
def test_a_fault_behind_an_impaired_network_is_decided_as_the_scenario_expects(
        lab_tools: None, tmp_path: Path, scenario: str) -> None:
    """The neighbourhood unimpaired decides these two as the scenario's `expect` says (as
    the whole fleet does, tests/commands/test_fleet.py): so must it impaired."""
    case = load_scenario(REPO / "configs" / "scenarios" / f"{scenario}.yaml",
                         load_grid(REPO / "configs" / "microgrid.yaml"))
    logs, report = impaired_fleet(tmp_path, scenario)
    assert decided(logs) == (dict(case.expected_trips or {}), case.expected_breakers)
    assert "**As expected.**" in report
    assert_impaired(logs, report)


def test_a_silent_relay_behind_an_impaired_network_gives_the_unimpaired_decisions(
        lab_tools: None, tmp_path: Path, scd: SclDocument, grid: Grid,
        groups: dict[str, SettingGroups]) -> None:
    """R23 silent: in the neighbourhood the remote backup differs from the whole fleet's
    (R43 is not there), so the reference is the neighbourhood unimpaired, run by the
    in-memory fleet: the nodes the daemons run, on a model clock, which decide as the
    namespace fleet does (test_memory.py). The live `--baseline` comparison is the
    command's, and its report part is tested in test_impaired_report.py."""
    scenario = REPO / "configs" / "scenarios" / "l23-r23-silent.yaml"
    unimpaired = outcome(run_in_memory(scd, grid, groups, scenario, NEIGHBOURHOOD.split(",")),
                         "GRID")
    assert unimpaired[0].get("R32") == 3, unimpaired
    logs, report = impaired_fleet(tmp_path, "l23-r23-silent")
    assert decided(logs) == unimpaired
    assert_impaired(logs, report)
