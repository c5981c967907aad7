"""The fleet in one process on a model clock, without root: R12's neighbourhood and the
grid node through the shipped L12 fault make the decisions the namespace fleet makes
(tests/commands/test_fleet.py), and every shipped scenario on the whole fleet does what its
file expects."""

from __future__ import annotations

import shutil
import subprocess
import sys
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest

from ied.fleet.decisions import outcome
from ied.fleet.memory import EPOCH
from ied.grid.scenario import load_scenario
from ied.grid.topology import Grid
from ied.protection.groups import SettingGroups
from ied.relay.node import RelayNode
from ied.relay.wiring import relay_wiring
from ied.runtime.log_events import DECISION
from ied.scl.model import SclDocument
from ied.scl.naming import DataSetNames
from ied.scl.resolve import resolve_ied
from ied.security.keys import KeyRing, KeyStore
from ied.security.mac import HMAC_SHA256_128
from ied.security.provision import provision_keystore, rotation

from .conftest import REPO, fleet, run

L12 = REPO / "configs" / "scenarios" / "l12-pole-pole.yaml"
SCENARIOS = sorted((REPO / "configs" / "scenarios").glob("*.yaml"))
NEIGHBOURHOOD = ("R12", "R21", "R23", "R24", "R25", "R32", "R42", "R52")
_sockets: list[tuple[Any, ...]] | None = None  # sockets made while a test watches


def _watch_sockets(event: str, args: tuple[Any, ...]) -> None:
    if event == "socket.__new__" and _sockets is not None:
        _sockets.append(args)


sys.addaudithook(_watch_sockets)  # for the test process's life: hooks cannot be removed


@pytest.fixture(autouse=True)
def no_sockets() -> Iterator[None]:
    """The fleet runs without opening a socket of any kind."""
    global _sockets
    _sockets = []
    try:
        yield
        assert _sockets == [], _sockets
    finally:
        _sockets = None


def test_l12_fault_trips_r12_and_r21_by_rule_1_and_opens_exactly_their_breakers(
        scd: SclDocument, grid: Grid, groups: dict[str, SettingGroups]) -> None:
    logs = run(scd, grid, groups, L12, NEIGHBOURHOOD)
    trips, opened = outcome(logs, "GRID")
    assert trips == {"R12": 1, "R21": 1}  # nobody else trips, before or after the clearing
    assert opened == {"R12", "R21"}
    case = load_scenario(L12, grid)
    assert (trips, opened) == (case.expected_trips, case.expected_breakers)
    supervision = [r for name in NEIGHBOURHOOD for r in logs[name] if r["event"] != DECISION]
    assert supervision == []  # no frame rejected, no stream lost on the way


def test_the_same_inputs_give_the_same_run_to_the_record(
        scd: SclDocument, grid: Grid, groups: dict[str, SettingGroups]) -> None:
    assert run(scd, grid, groups, L12, NEIGHBOURHOOD) == run(scd, grid, groups, L12,
                                                             NEIGHBOURHOOD)


def test_with_every_stream_authenticated_the_run_is_the_same_to_the_record(
        scd: SclDocument, grid: Grid, groups: dict[str, SettingGroups]) -> None:
    """A key file for every control block (as `ied keys generate` writes and `ied fleet
    --keys` hands out): every stream is signed and checked, and the run logs exactly what
    the plain run logs, so no frame was refused and every decision is the same."""
    names = DataSetNames.from_document(scd)
    keys = provision_keystore([*names.goose, *names.sv], HMAC_SHA256_128, seed="test")
    secured = fleet(scd, grid, groups, L12, NEIGHBOURHOOD, keys)
    logs = secured.run()
    assert logs == run(scd, grid, groups, L12, NEIGHBOURHOOD)
    for station in secured.stations[:-1]:
        node = station.node
        assert isinstance(node, RelayNode)
        assert node.publisher.keys is not None
        assert all(s.security_required for s in node.goose_in.streams())
        assert node.sv_in.counts["accepted:sample"] > 0
    assert secured.grid.trips_in.counts.get("accepted:new-state", 0) > 0


def test_keys_rotating_mid_fault_give_the_same_run_to_the_record(
        scd: SclDocument, grid: Grid, groups: dict[str, SettingGroups]) -> None:
    """Every stream's key 1 ends at 110 ms of UTC (EPOCH + model time), 10 ms into the
    fault, and key 2 starts 20 ms before: every publisher switches at 90 ms, and the run
    logs what the plain run logs, so no frame was refused across the rotation."""
    names = DataSetNames.from_document(scd)
    keys = provision_keystore([*names.goose, *names.sv], HMAC_SHA256_128, seed="test",
                     schedule=rotation(EPOCH - 1.0, 1.09, 2, 0.02))
    ring = keys.ring(next(iter(names.sv)))
    assert [(k.valid_from, k.valid_until) for k in ring.keys.values()] == [
        (EPOCH - 1.0, pytest.approx(EPOCH + 0.11)), (pytest.approx(EPOCH + 0.09), EPOCH + 1.18)]
    logs = fleet(scd, grid, groups, L12, NEIGHBOURHOOD, keys).run()
    assert logs == run(scd, grid, groups, L12, NEIGHBOURHOOD)
    key_1_only = KeyStore({name: KeyRing(HMAC_SHA256_128, {1: r.keys[1]})
                           for name, r in keys.rings.items()})
    with pytest.raises(ValueError, match="no key valid"):  # so key 2 did sign the end
        fleet(scd, grid, groups, L12, NEIGHBOURHOOD, key_1_only).run()


def test_a_key_that_ends_with_no_successor_is_refused_as_expired(
        scd: SclDocument, grid: Grid, groups: dict[str, SettingGroups]) -> None:
    """R21's status key ends at 50 ms of UTC in its subscribers' file, while R21 (its file
    not renewed) signs with it on: from then R12 refuses R21's frames as auth-key-expired,
    judged on UTC, and R21 goes stale at R12 when its last frame's TAL runs out."""
    names = DataSetNames.from_document(scd)
    keys = provision_keystore([*names.goose, *names.sv], HMAC_SHA256_128, seed="test")
    r21 = relay_wiring(resolve_ied(scd, "R21")).status.gocb_ref
    kept = keys.ring(r21)
    ending = replace(kept.keys[1], valid_until=EPOCH + 0.05)
    secured = fleet(scd, grid, groups, L12, NEIGHBOURHOOD,
                    KeyStore({**keys.rings, r21: KeyRing(HMAC_SHA256_128, {1: ending})}))
    for station in secured.stations:
        if station.name == "R21":
            station.node.publisher.keys = kept  # type: ignore[attr-defined]
    logs = secured.run()
    refused = [r for r in logs["R12"] if r.get("stream") == r21 and r["kind"] != "accepted"]
    assert refused and refused[0]["reason"] == "auth-key-expired"
    assert {(r["kind"], r["reason"]) for r in refused} == {
        ("rejected", "auth-key-expired"), ("stale", "tal-expired")}
    assert not any(r.get("reason") == "auth-key-expired" for r in logs["R21"])


@pytest.mark.parametrize("path", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_every_shipped_scenario_does_what_it_says_on_the_whole_fleet(
        scd: SclDocument, grid: Grid, groups: dict[str, SettingGroups], path: Path) -> None:
    case = load_scenario(path, grid)
    assert case.expected_trips is not None and case.expected_breakers is not None
    relays = [ied.name for ied in scd.ieds if ied.type == "relay"]
    trips, opened = outcome(run(scd, grid, groups, path, relays), "GRID")
    assert trips == dict(case.expected_trips)
    assert opened == case.expected_breakers


DROP_ALL = ("setpriv", "--bounding-set=-all", "--inh-caps=-all", "--")


@pytest.mark.skipif(shutil.which("setpriv") is None, reason="setpriv (util-linux) not installed")
def test_the_l12_case_runs_in_a_process_without_any_privilege() -> None:
    """Root here is not needed: the L12 case passes in a process holding no capability, where
    a raw socket or a network namespace would be refused."""
    caps = subprocess.run([*DROP_ALL, "grep", "^CapEff:", "/proc/self/status"],
                          capture_output=True, text=True, check=True).stdout.split()
    assert caps == ["CapEff:", "0000000000000000"]
    l12 = test_l12_fault_trips_r12_and_r21_by_rule_1_and_opens_exactly_their_breakers
    case = f"{__file__}::{l12.__name__}"
    proc = subprocess.run([*DROP_ALL, sys.executable, "-m", "pytest", "-q", "-p",
                           "no:cacheprovider", case], capture_output=True, text=True,
                          cwd=REPO, timeout=300)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert "1 passed" in proc.stdout
