"""The fleet in one process, on a model clock: relay nodes and the grid-state publisher's
node on one in-memory hub, with no root, no namespaces, no sockets and no wall clock.

The same nodes the daemons run, wired from the same SCD, settings and scenario, so what
they decide here is what the namespace fleet (ied.fleet.run) must decide. Time is driven,
not waited for: the clock jumps to the earliest deadline of any node, the nodes due then
fire, and every frame they send is delivered, with every frame that causes, until the hub
is quiet. A sample's frames and the trips they cause are thus all delivered before the next
sample: the lockstep the namespace fleet keeps with a lead of one sample (docs/pacing.md).
Every run of the same inputs is the same, to the frame.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from ied.grid.scenario import Scenario
from ied.grid.topology import Grid
from ied.link.memory import MemoryHub, MemoryLink
from ied.protection.groups import SettingGroups
from ied.protection.settings import ProtectionSettings
from ied.relay.node import RelayNode
from ied.relay.wiring import relay_wiring
from ied.runtime.node import Node, NodeOutput
from ied.runtime.pacing import locate_in
from ied.scl.model import SclDocument
from ied.scl.resolve import resolve_ied
from ied.security.keys import KeyStore
from ied.simulator.node import GridNode
from ied.simulator.wiring import grid_wiring

EPOCH = 1_700_000_000.0  # UTC at model time 0: a fixed instant, so every run is the same


@dataclass(slots=True)
class MemoryOrigins:
    """The relays' marks on the hub (each node's own, `gate.mark`), read as a relay daemon
    reads its neighbours' files (ied.runtime.pacing.NeighbourMarks)."""

    marks: dict[str, Any]
    lead: int

    def locate(self, relay: str, st_num: int) -> tuple[int, int] | None:
        return locate_in(self.marks.get(relay), st_num, self.lead)


@dataclass(slots=True)
class Station:
    """One IED on the hub, and the records its daemon would have logged."""

    name: str
    node: Node
    link: MemoryLink
    log: list[dict[str, Any]] = field(default_factory=list)

    def emit(self, out: NodeOutput) -> None:
        self.link.send_all(out.frames)
        self.log += ({"event": r.event, "level": r.level, **r.fields()} for r in out.records())


class MemoryFleet:
    """`relays` (less the scenario's silenced ones, as `ied fleet` leaves them out) and the
    grid node, sending only the merging units some running relay listens to. Each station
    receives what its port on the lab's bridge would: the streams its SCL wiring names.
    `keys` go to every node, as `ied fleet --keys` hands its key file to every process.
    The relays take a neighbour's status `lead` samples after the one it was made on, as
    behind a simulator that leads by `lead` (ied.relay.inbox); delivery here is lockstep,
    so any lead of 1 or more is kept."""

    def __init__(self, doc: SclDocument, relays: Sequence[str],
                 groups: Mapping[str, SettingGroups], protection: ProtectionSettings,
                 grid: Grid, scenario: Scenario, *, rate: float | None = None,
                 grid_name: str = "GRID", keys: KeyStore | None = None,
                 lead: int = 1) -> None:
        self.scenario = scenario
        hub = MemoryHub()
        running = [r for r in relays if r not in scenario.silenced_relays]
        self.stations: list[Station] = []
        statuses = []
        origins = MemoryOrigins({}, lead)
        for name in running:
            wiring = relay_wiring(resolve_ied(doc, name))
            link = hub.link(groups=wiring.multicast_groups())
            node = RelayNode(wiring, groups[name], protection, link.mac, keys=keys,
                             origins=origins)
            origins.marks[name] = node.gate.mark
            self.stations.append(Station(name, node, link))
            statuses.append(wiring.status.dst_mac)
        wiring = grid_wiring(doc, grid_name)
        link = hub.link(groups=statuses)
        self.grid = GridNode(
            wiring, scenario.build_model(grid), link.mac,
            sample_rate=rate or wiring.merging_units[0].stream.smp_rate,
            clearing=protection.coordination.clearing, start=0.0,
            silent=frozenset(scenario.silenced_relays),
            merging_units=frozenset(wiring.units_heard_by(running)), keys=keys,
            origins=origins)
        self.stations.append(Station(grid_name, self.grid, link))

    def run(self) -> dict[str, list[dict[str, Any]]]:
        """Through the scenario's duration of model time, once; each IED's records by name,
        as `ied.fleet.run.read_log` reads them from a daemon's log (less its lifecycle
        lines)."""
        stations, grid = self.stations, self.grid
        try:
            for station in stations:
                station.emit(station.node.start(0.0, EPOCH))
            self._deliver(0.0)
            while grid.model.time_s < self.scenario.duration_s:
                now = min(station.node.next_deadline() for station in stations)
                for station in stations:
                    if station.node is grid and grid.next_sample() <= now:
                        station.emit(grid.sample(now, EPOCH + now))
                    if station.node.next_deadline() <= now:
                        station.emit(station.node.poll(now, EPOCH + now))
                self._deliver(now)
        finally:
            for station in stations:
                station.link.close()
        return {station.name: station.log for station in stations}

    def _deliver(self, now: float) -> None:
        """Every frame on the hub to its receivers, and what they send back, until quiet."""
        moved = True
        while moved:
            moved = False
            for station in self.stations:
                while (frame := station.link.recv(0)) is not None:
                    station.emit(station.node.receive(frame, now, EPOCH + now))
                    moved = True
