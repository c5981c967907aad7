"""`ied relay` daemons over real GOOSE: R12 and its seven neighbours, each its own process in
its own namespace, configured from the generated SCD. A scripted stand-in for the grid sends
the merging units' currents (SV) and the grid condition (GOOSE), and clears a breaker 24 ms
after its relay's trip GOOSE arrives, as the grid-state publisher will."""

from __future__ import annotations

import json
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest
import yaml

from ied.commands.status import query
from ied.data import Data
from ied.fleet.lab import Host, Lab
from ied.goose.publisher import GoosePublisher
from ied.goose.subscriber import GooseSubscriber
from ied.protection.groups import GridCondition, derive_setting_groups
from ied.protection.settings import ProtectionSettings
from ied.relay.wiring import RelayWiring
from ied.scl.loader import load
from ied.sv.publisher import SvPublisher
from tests.relay.peers import PROTECTION, SCD, r12_groups, wiring_of

pytestmark = [pytest.mark.netns]

NEIGHBOURHOOD = ("R12", "R21", "R23", "R24", "R25", "R32", "R42", "R52")
# The paper leaves t_reset = 5 ms between R23's breaker opening (24 ms) and R12's delayed trip
# (29 ms). Relays time on their SV sample clock, but the trip GOOSE still crosses processes
# that a loaded 2-core host schedules late, so these tests widen t_reset; the pure machine
# tests hold the paper's exact timing.
RELAY_RESET_MS = 30
RATE = 1000          # samples/s the stand-in sends per merging unit
TIMEOUT = 20.0       # seconds any expected event may take on a loaded machine
SETTINGS: ProtectionSettings = PROTECTION


def write_config(path: Path) -> Path:
    config = yaml.safe_load((SCD.parents[1] / "configs" / "microgrid.yaml").read_text())
    config["protection"]["coordination_ms"]["t_relay_reset"] = RELAY_RESET_MS
    path.write_text(yaml.safe_dump(config))
    return path


def write_settings(path: Path) -> dict[str, float]:
    """R12's groups from Table III; the others one group each from a 600 A minimum fault
    current. Returns each relay's active pickup."""
    relays = {"R12": r12_groups()}
    for name in NEIGHBOURHOOD[1:]:
        relays[name] = derive_setting_groups(
            name, {GridCondition(): 600.0},
            margin=SETTINGS.pickup_margin, curve=SETTINGS.default_curve,
            time_multiplier=SETTINGS.time_multiplier)
    path.write_text(yaml.safe_dump({"relays": {k: v.to_dict() for k, v in relays.items()}}))
    return {name: groups.fallback.pickup_a for name, groups in relays.items()}


class Daemon:
    """One `ied relay` process and the JSON lines it logs."""

    def __init__(self, host: Host, name: str, settings: Path, config: Path,
                 run_dir: Path) -> None:
        self.name = name
        self.socket = run_dir / f"{name}.sock"
        self.lines: list[dict[str, Any]] = []
        self.changed = threading.Condition()
        self.proc = host.popen(
            [sys.executable, "-m", "ied", "relay", "--scl", str(SCD), "--ied", name,
             "--iface", host.iface, "--settings", str(settings), "--config", str(config),
             "--status-socket", str(self.socket)],
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        assert self.proc.stderr is not None
        for raw in self.proc.stderr:
            try:
                record = json.loads(raw)
            except ValueError:
                record = {"event": raw.decode(errors="replace").strip()}
            with self.changed:
                self.lines.append(record)
                self.changed.notify_all()

    def wait_for(self, test: Callable[[dict[str, Any]], bool], what: str) -> dict[str, Any]:
        deadline = time.monotonic() + TIMEOUT
        with self.changed:
            while True:
                found = next((r for r in self.lines if test(r)), None)
                if found is not None:
                    return found
                if self.proc.poll() is not None and not self.changed.wait(0.5):
                    raise AssertionError(f"{self.name} exited before {what}: {self.lines}")
                if not self.changed.wait(max(0.0, deadline - time.monotonic())):
                    raise AssertionError(f"{self.name}: no {what} in {TIMEOUT} s: {self.lines}")

    def decisions(self, kind: str) -> list[dict[str, Any]]:
        with self.changed:
            return [r for r in self.lines if r.get("decision") == kind]


class GridStandIn:
    """Sends every merging unit's currents and the grid condition; opens a relay's breaker
    24 ms (eq. (1) minus t_reset) after its trip GOOSE arrives, ending the current through it
    and through every relay fed across it (`fed_through`)."""

    def __init__(self, host: Host, wirings: dict[str, RelayWiring]) -> None:
        self.link = host.socket()
        self.wirings = wirings
        self.amps: dict[str, float] = dict.fromkeys(wirings, 0.0)
        self.fed_through: dict[str, set[str]] = {}
        self.trips: dict[str, float] = {}
        self.first_status: dict[str, Any] = {}  # relay -> its first status frame on the wire
        self.lock = threading.Lock()
        streams = {w.measurement.stream.sv_id: w.measurement.stream for w in wirings.values()}
        self.mus = {sv_id: SvPublisher(replace(s, smp_rate=RATE), host.mac, announce_rate=True)
                    for sv_id, s in streams.items()}
        grid = next(iter(wirings.values())).grid
        assert grid is not None
        self.grid_entries = len(grid.breakers) + len(grid.sources)
        self.grid = GoosePublisher(grid.stream, host.mac)
        self.statuses = GooseSubscriber([w.status for w in wirings.values()])
        self.by_ref = {w.status.gocb_ref: name for name, w in wirings.items()}
        self.stop = threading.Event()
        self.thread = threading.Thread(target=self._run, daemon=True)

    def fault(self, amps: dict[str, float], fed_through: dict[str, set[str]]) -> None:
        with self.lock:
            self.amps.update(amps)
            self.fed_through = fed_through

    def _run(self) -> None:
        start = time.monotonic()
        self.link.send(self.grid.change(
            (Data("boolean", True),) * self.grid_entries, start, time.time()))
        n = 0
        while not self.stop.is_set():
            now = time.monotonic()
            with self.lock:
                for breaker, tripped_at in self.trips.items():
                    if now - tripped_at >= SETTINGS.coordination.clearing:
                        for relay in self.fed_through.get(breaker, {breaker}):
                            self.amps[relay] = 0.0
                for sv_id, mu in self.mus.items():
                    values = [0] * mu.config.num_channels
                    for name, w in self.wirings.items():
                        if w.measurement.stream.sv_id == sv_id:
                            values[w.measurement.channel] = round(self.amps[name] * 1000)
                    frame = mu.sample(tuple(values))
                    if frame is not None:
                        self.link.send(frame)
            for frame in self.grid.poll(now):
                self.link.send(frame)
            while (frame := self.link.recv(0)) is not None:
                for event in self.statuses.receive(frame, time.monotonic()):
                    message = event.message
                    if event.kind == "accepted":
                        name = self.by_ref[message.pdu.gocb_ref]  # type: ignore[union-attr]
                        with self.lock:
                            self.first_status.setdefault(name, message)
                    if event.kind == "accepted" and message.pdu.all_data[2].value:  # type: ignore[union-attr]
                        name = self.by_ref[message.pdu.gocb_ref]  # type: ignore[union-attr]
                        with self.lock:
                            self.trips.setdefault(name, time.monotonic())
            n += 1
            time.sleep(max(0.0, start + n / RATE - time.monotonic()))

    def __enter__(self) -> GridStandIn:
        self.thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop.set()
        self.thread.join(timeout=5)


@pytest.fixture
def neighbourhood(lab: Lab, tmp_path: Path) -> Iterator[tuple[dict[str, Daemon], GridStandIn,
                                                              dict[str, float]]]:
    scd = load(SCD)
    wirings = {name: wiring_of(scd, name) for name in NEIGHBOURHOOD}
    pickups = write_settings(tmp_path / "settings.yaml")
    grid_host = lab.add_host("grid")
    hosts = {name: lab.add_host(name) for name in NEIGHBOURHOOD}
    for name, wiring in wirings.items():  # a managed switch: each port gets what it asks for
        for group in wiring.multicast_groups():
            lab.add_mdb(hosts[name], group)
        lab.add_mdb(grid_host, wiring.status.dst_mac)
    with GridStandIn(grid_host, wirings) as grid:
        config = write_config(tmp_path / "microgrid.yaml")
        daemons = {name: Daemon(hosts[name], name, tmp_path / "settings.yaml", config, tmp_path)
                   for name in NEIGHBOURHOOD}
        for daemon in daemons.values():
            daemon.wait_for(lambda r: r.get("event") == "relay running", "start-up")
        # Started in parallel, a relay may miss a neighbour's first burst; the heartbeat
        # brings it. Each case starts once R12 has heard every stream it subscribes to.
        wait_healthy(daemons["R12"], lambda s: not s["unheard_streams"], "every stream heard")
        yield daemons, grid, pickups


def wait_healthy(daemon: Daemon, condition: Callable[[dict[str, Any]], bool], what: str
                 ) -> dict[str, Any]:
    """Ask the relay's status socket until the condition holds (bounded)."""
    deadline = time.monotonic() + TIMEOUT
    while True:
        status = query(daemon.socket)
        if condition(status):
            return status
        if time.monotonic() > deadline:
            raise AssertionError(f"{daemon.name}: {what} not reached: {status}")
        time.sleep(0.05)


def test_own_line_fault_trips_r12_and_r21_by_rule_1(neighbourhood: Any) -> None:
    daemons, grid, pickups = neighbourhood
    wait_healthy(daemons["R12"], lambda s: s["health"] == 1, "healthy with all neighbours")
    grid.fault({"R12": 3 * pickups["R12"], "R21": 3 * pickups["R21"]},
               {"R12": {"R12"}, "R21": {"R21"}})
    for name in ("R12", "R21"):
        trip = daemons[name].wait_for(lambda r: r.get("decision") == "Trip", "a trip")
        assert trip["rule"] == 1, trip
    assert not daemons["R23"].decisions("Trip")


def test_downstream_fault_with_r23_healthy_leaves_the_trip_to_r23(neighbourhood: Any) -> None:
    daemons, grid, pickups = neighbourhood
    wait_healthy(daemons["R12"], lambda s: s["health"] == 1, "healthy with all neighbours")
    grid.fault({"R12": 3 * pickups["R12"], "R23": 3 * pickups["R23"],
                "R32": 3 * pickups["R32"]},
               {"R23": {"R12", "R23"}, "R32": {"R32"}})
    for name in ("R23", "R32"):
        trip = daemons[name].wait_for(lambda r: r.get("decision") == "Trip", "a trip")
        assert trip["rule"] == 1, trip
    daemons["R12"].wait_for(lambda r: r.get("decision") == "TripDelayed", "rule 2 armed")
    daemons["R12"].wait_for(lambda r: r.get("decision") == "Drop", "drop-off after R23 cleared")
    assert not daemons["R12"].decisions("Trip"), [
        r for name in ("R12", "R23", "R32") for r in daemons[name].lines if "decision" in r]


def test_downstream_fault_with_r23_silent_trips_r12_by_rule_3(neighbourhood: Any) -> None:
    daemons, grid, pickups = neighbourhood
    r23 = daemons["R23"]
    r23.proc.terminate()
    assert r23.proc.wait(timeout=TIMEOUT) == 0
    r23_ref = wiring_of(load(SCD), "R23").status.gocb_ref
    wait_healthy(daemons["R12"], lambda s: r23_ref in s["stale_streams"], "R23 seen stale")
    grid.fault({"R12": 3 * pickups["R12"], "R32": 3 * pickups["R32"]},
               {"R12": {"R12"}, "R32": {"R32"}})
    trip = daemons["R12"].wait_for(lambda r: r.get("decision") == "Trip", "a backup trip")
    assert trip["rule"] == 3, trip


def test_status_frames_on_the_wire_carry_what_the_scl_says(neighbourhood: Any) -> None:
    """Every daemon's status GOOSE, as received over the bridge, has the gocbRef, datSet,
    APPID, destination MAC, VLAN and confRev of its control block in the SCD."""
    _, grid, _ = neighbourhood
    scd = load(SCD)
    deadline = time.monotonic() + TIMEOUT
    while len(grid.first_status) < len(NEIGHBOURHOOD) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert set(grid.first_status) == set(NEIGHBOURHOOD)
    for name, frame in grid.first_status.items():
        expected = wiring_of(scd, name).status
        header, pdu = frame.header, frame.pdu
        assert (pdu.gocb_ref, pdu.dat_set, pdu.conf_rev, pdu.go_id) == (
            expected.gocb_ref, expected.dat_set, expected.conf_rev, expected.go_id), name
        assert (header.dst, header.appid, header.vlan_id, header.vlan_priority) == (
            expected.dst_mac, expected.appid, expected.vlan_id, expected.vlan_priority), name
        assert pdu.num_dat_set_entries == expected.num_entries, name
