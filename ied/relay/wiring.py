"""What a relay IED publishes and listens to, read from its resolved SCL configuration.

SCL is the only source: the status GOOSE it publishes, the neighbours it listens to in their
roles (ExtRef intAddr tags), the grid-condition stream with the place of every breaker and
source in it, and its own current channel in its bus's merging-unit SV stream.
"""

from __future__ import annotations

from dataclasses import dataclass

from ied.goose.stream import GooseStreamConfig
from ied.protection.roles import NeighbourRoles
from ied.scl.errors import SclError
from ied.scl.resolve import IedConfiguration, SvPublication
from ied.scl.roles import GRID_CONDITION, MEASUREMENT, NEIGHBOUR_ROLES
from ied.sv.stream import SvStreamConfig

MILLIAMPS = 0.001  # A per LSB of the merging units' INT32 current channels


@dataclass(frozen=True, slots=True)
class NeighbourInput:
    name: str
    role: str
    stream: GooseStreamConfig
    pickup_entry: int           # allData index of the neighbour's pickup


@dataclass(frozen=True, slots=True)
class GridInput:
    stream: GooseStreamConfig
    breakers: tuple[tuple[int, str, str], ...]  # (allData index, line, relay) per breaker
    sources: tuple[tuple[int, str], ...]    # (allData index, source name)


@dataclass(frozen=True, slots=True)
class MeasurementInput:
    stream: SvStreamConfig
    channel: int                # the relay's (value, quality) pair in the ASDU


@dataclass(frozen=True, slots=True)
class RelayWiring:
    name: str
    status: GooseStreamConfig
    status_members: int
    roles: NeighbourRoles
    neighbours: tuple[NeighbourInput, ...]
    grid: GridInput | None
    measurement: MeasurementInput

    def multicast_groups(self) -> frozenset[bytes]:
        """Every destination MAC this relay listens to: what a managed switch (or the lab's
        static multicast entries) forwards to its port."""
        groups = {n.stream.dst_mac for n in self.neighbours}
        groups.add(self.measurement.stream.dst_mac)
        if self.grid is not None:
            groups.add(self.grid.stream.dst_mac)
        return frozenset(groups)


def _goose_stream(stream: object, what: str) -> GooseStreamConfig:
    if not isinstance(stream, GooseStreamConfig):
        raise SclError(f"{what}: its control block has no usable GSE address")
    return stream


def relay_wiring(config: IedConfiguration) -> RelayWiring:
    """SclError with a one-line reason when the IED is not a relay as the generator writes."""
    name = config.name
    config.require_bound()
    if not config.goose or config.goose[0].stream is None:
        raise SclError(f"{name} publishes no GOOSE status with an address")
    status = config.goose[0]
    neighbours = []
    for sub in config.subscriptions:
        if sub.role in NEIGHBOUR_ROLES and sub.tag("sig") == "pickup":
            neighbours.append(NeighbourInput(
                sub.publisher, sub.role or "",
                _goose_stream(sub.stream, f"{name}: neighbour {sub.publisher}"),
                sub.positions[0].entry))
    found = config.neighbours()
    if found.opposite_adjacent is None:
        raise SclError(f"{name} has no opposite adjacent relay among its ExtRefs")
    roles = NeighbourRoles(found.opposite_adjacent, found.downstream_same,
                           found.downstream_opposite)
    grid_subs = config.by_role(GRID_CONDITION)
    grid = None
    if grid_subs:
        grid = GridInput(
            _goose_stream(grid_subs[0].stream, f"{name}: grid condition"),
            tuple((s.positions[0].entry, s.tag("line") or "", s.tag("relay") or "")
                  for s in grid_subs if s.tag("sig") == "breaker"),
            tuple((s.positions[0].entry, s.tag("source") or "") for s in grid_subs
                  if s.tag("sig") == "source"))
    currents = [s for s in config.by_role(MEASUREMENT) if s.tag("sig") == "current"]
    if not currents or not isinstance(currents[0].publication, SvPublication):
        raise SclError(f"{name} subscribes to no Sampled Values current channel")
    publication = currents[0].publication
    if publication.stream is None:
        raise SclError(f"{name}: the merging unit {publication.ied_name} has no SMV address")
    measurement = MeasurementInput(publication.stream,
                                   publication.channel(currents[0].positions[0].entry))
    return RelayWiring(name, status.stream, len(status.members), roles,
                       tuple(neighbours), grid, measurement)
