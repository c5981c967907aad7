"""What the grid-state publisher sends and listens to, read from the SCD.

It publishes the grid condition GOOSE of its own IED (one BOOLEAN per breaker, then per
source, named by the LN prefixes BRK_<relay> and SRC_<source>), the Sampled Values of every
merging unit (one channel per relay at the bus, named by the TCTR prefix), and it subscribes
to every relay's trip (ExtRefs with role=trip).
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass

from ied.goose.stream import GooseStreamConfig
from ied.scl.errors import SclError
from ied.scl.model import SclDocument
from ied.scl.resolve import resolve_ied
from ied.scl.roles import TRIP
from ied.sv.stream import SvStreamConfig

MERGING_UNIT_TYPE = "merging-unit"
_GRID_MEMBER = re.compile(r"/(?P<kind>BRK|SRC)_(?P<name>[A-Za-z0-9]+?)GGIO\d")
_MU_MEMBER = re.compile(r"/(?P<relay>[A-Za-z0-9]+?)TCTR\d+\.Amp\.instMag\.i$")


@dataclass(frozen=True, slots=True)
class TripInput:
    relay: str
    stream: GooseStreamConfig
    trip_entry: int


@dataclass(frozen=True, slots=True)
class MergingUnit:
    name: str
    stream: SvStreamConfig
    relays: tuple[str, ...]     # relay of each channel, in channel order


@dataclass(frozen=True, slots=True)
class GridWiring:
    name: str
    condition: GooseStreamConfig
    breakers: tuple[str, ...]   # relay names, in allData order
    sources: tuple[str, ...]    # source names, after the breakers
    trips: tuple[TripInput, ...]
    merging_units: tuple[MergingUnit, ...]

    def units_heard_by(self, relays: Iterable[str]) -> list[str]:
        """The merging units some of `relays` listen to, by name: all a run of just those
        relays needs the grid to send."""
        running = set(relays)
        return sorted(mu.name for mu in self.merging_units if running & set(mu.relays))


def grid_wiring(doc: SclDocument, name: str) -> GridWiring:
    config = resolve_ied(doc, name)
    config.require_bound()
    if not config.goose or config.goose[0].stream is None:
        raise SclError(f"{name} publishes no grid-condition GOOSE with an address")
    publication = config.goose[0]
    breakers: list[str] = []
    sources: list[str] = []
    for member in publication.members:
        found = _GRID_MEMBER.search(member.ref)
        if found is None:
            raise SclError(f"{name}: data set member {member.ref} is neither BRK_ nor SRC_")
        (breakers if found["kind"] == "BRK" else sources).append(found["name"])
    trips = tuple(
        TripInput(s.tag("relay") or s.publisher, s.stream, s.positions[0].entry)
        for s in config.by_role(TRIP) if isinstance(s.stream, GooseStreamConfig))
    units = []
    for ied in doc.ieds:
        if ied.type != MERGING_UNIT_TYPE:
            continue
        mu = resolve_ied(doc, ied.name)
        if not mu.sv or mu.sv[0].stream is None:
            raise SclError(f"merging unit {ied.name} has no SMV address")
        relays = tuple(m["relay"] for m in (_MU_MEMBER.search(x.ref) for x in mu.sv[0].members)
                       if m is not None)
        units.append(MergingUnit(ied.name, mu.sv[0].stream, relays))
    if not units:
        raise SclError("the SCD holds no merging units (IED type 'merging-unit')")
    return GridWiring(name, publication.stream, tuple(breakers), tuple(sources), trips,
                      tuple(units))
