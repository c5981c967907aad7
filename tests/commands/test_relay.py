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
from contextlib import contextmanager
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest
import yaml

from ied.data import Data
from ied.fleet.lab import Host, Lab
from ied.goose.publisher import GoosePublisher
from ied.goose.subscriber import GooseSubscriber
from ied.protection.groups import GridCondition, derive_setting_groups
from ied.protection.settings import ProtectionSettings
from ied.relay.status import query
from ied.relay.wiring import RelayWiring
from ied.runtime.pacing import RelayMarks, SimulatorBoard, board_path
from ied.scl.loader import load
from ied.sv.publisher import SvPublisher
from tests.relay.peers import PROTECTION, SCD, r12_groups, wiring_of

pytestmark = [pytest.mark.netns]

NEIGHBOURHOOD = ("R12", "R21", "R23", "R24", "R25", "R32", "R42", "R52")
# The shipped configuration, t_reset = 5 ms included: the stand-in paces the relays in
# lockstep, so R23's breaker opens 24 samples after its trip whatever the host's load.
CONFIG = SCD.parents[1] / "configs" / "microgrid.yaml"
RATE = 1000          # samples/s the stand-in sends per merging unit
TIMEOUT = 20.0       # seconds any expected event may take on a loaded machine
SETTINGS: ProtectionSettings = PROTECTION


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
    24 ms of samples (eq. (1) minus t_reset) after the sample its trip GOOSE arrived at,
    ending the current through it and through every relay fed across it (`fed_through`).
    It paces itself as `ied grid` does: sample n goes out only once every relay has
    processed sample n - 1, and it tells the relays' fleet clocks the model time it sent."""

    def __init__(self, host: Host, wirings: dict[str, RelayWiring], run_dir: Path) -> None:
        self.link = host.socket()
        self.wirings = wirings
        self.run_dir = run_dir
        self.amps: dict[str, float] = dict.fromkeys(wirings, 0.0)
        self.fed_through: dict[str, set[str]] = {}
        self.trips: dict[str, int] = {}         # relay -> sample its trip arrived at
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
        self.board = SimulatorBoard(board_path(run_dir), 1 / RATE)
        self.marks: RelayMarks | None = None
        self.clearing = round(SETTINGS.coordination.clearing * RATE)
        self.stop = threading.Event()
        self.thread = threading.Thread(target=self._run, daemon=True)

    def pace(self) -> None:
        """From now on, wait for every relay running now (each keeps a progress mark)."""
        with self.lock:
            self.marks = RelayMarks(self.run_dir, self.wirings, rate=RATE, lead=1)

    def fault(self, amps: dict[str, float], fed_through: dict[str, set[str]]) -> None:
        with self.lock:
            self.amps.update(amps)
            self.fed_through = fed_through

    def _wait_for_relays(self, marks: RelayMarks, n: int) -> None:
        while marks.laggards(n) and not self.stop.is_set():
            marks.drop(marks.gone())  # a relay a test stopped is no longer waited for
            time.sleep(0.0002)  # polling the marks, as the grid publisher does

    def _receive_statuses(self, n: int) -> None:
        while (frame := self.link.recv(0)) is not None:
            for event in self.statuses.receive(frame, time.monotonic()):
                if event.kind != "accepted":
                    continue
                message = event.message
                name = self.by_ref[message.pdu.gocb_ref]  # type: ignore[union-attr]
                with self.lock:
                    self.first_status.setdefault(name, message)
                    if message.pdu.all_data[2].value:  # type: ignore[union-attr]
                        self.trips.setdefault(name, n)

    def _run(self) -> None:
        """Until pace(): only the grid condition, as `ied grid` starts once every relay runs
        (a relay still starting would miss the newest sample, which lockstep waits for)."""
        self.link.send(self.grid.change(
            (Data("boolean", True),) * self.grid_entries, time.monotonic(), time.time()))
        n = 0
        due = time.monotonic()
        while not self.stop.is_set():
            with self.lock:
                marks = self.marks
            if marks is not None:
                if n == 0:
                    self.board.tick(0.0, time.monotonic())
                self._wait_for_relays(marks, n)
                self._receive_statuses(n)
                self._sample(n)
                self.board.tick(n / RATE, time.monotonic())
                n += 1
            for frame in self.grid.poll(time.monotonic()):
                self.link.send(frame)
            due = max(due + 1 / RATE, time.monotonic() - 1 / RATE)  # late: no catch-up burst
            time.sleep(max(0.0, due - time.monotonic()))

    def _sample(self, n: int) -> None:
        with self.lock:
            for breaker, tripped_at in self.trips.items():
                if n - tripped_at >= self.clearing:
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

    def __enter__(self) -> GridStandIn:
        self.thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop.set()
        self.thread.join(timeout=5)
        self.board.close()
        if self.marks is not None:
            self.marks.close()


@contextmanager
def lone_r12(lab: Lab, run_dir: Path) -> Iterator[tuple[Daemon, GridStandIn, dict[str, float]]]:
    """R12's daemon alone in the lab, paced by the grid stand-in, its port given every group
    it subscribes to; with every relay's active pickup."""
    wiring = wiring_of(load(SCD), "R12")
    pickups = write_settings(run_dir / "settings.yaml")
    grid_host, r12_host = lab.add_host("grid"), lab.add_host("R12")
    for group in wiring.multicast_groups():
        lab.add_mdb(r12_host, group)
    with GridStandIn(grid_host, {"R12": wiring}, run_dir) as grid:
        r12 = Daemon(r12_host, "R12", run_dir / "settings.yaml", CONFIG, run_dir)
        r12.wait_for(lambda r: r.get("event") == "relay running", "start-up")
        grid.pace()
        yield r12, grid, pickups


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
    with GridStandIn(grid_host, wirings, tmp_path) as grid:
        daemons = {name: Daemon(hosts[name], name, tmp_path / "settings.yaml", CONFIG, tmp_path)
                   for name in NEIGHBOURHOOD}
        for daemon in daemons.values():
            daemon.wait_for(lambda r: r.get("event") == "relay running", "start-up")
        grid.pace()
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
