"""The relays of the microgrid and their neighbour roles, derived from the `buses` and
`lines` of configs/microgrid.yaml (docs/design.md section 4).

Relay R<i><j> sits at bus i on line L(i,j) looking towards j; relays are numbered in line
order, the from-end first (R12, R21, R15, R51, ...). For relay Rij: opposite adjacent Rji;
downstream same-direction Rjk for every other line j-k at bus j; downstream
opposite-direction Rkj, the far end of each of those lines, looking back to j.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from ied.scl.errors import ConfigError
from ied.scl.roles import DOWNSTREAM_OPPOSITE, DOWNSTREAM_SAME, OPPOSITE_ADJACENT

_BUS = re.compile(r"[A-Za-z_]*(\d+)")


@dataclass(frozen=True, slots=True)
class Relay:
    name: str        # "R12"
    index: int       # 1-based, in relay order
    line: str        # "L12"
    bus: str         # "B1": where it sits
    remote_bus: str  # "B2": where it looks


@dataclass(frozen=True, slots=True)
class Neighbour:
    relay: Relay
    role: str


@dataclass(frozen=True, slots=True)
class Topology:
    buses: tuple[str, ...]
    bus_numbers: Mapping[str, int]
    relays: tuple[Relay, ...]
    sources: tuple[tuple[str, str], ...]  # (source name, bus), in file order

    def relay(self, name: str) -> Relay:
        found = next((r for r in self.relays if r.name == name), None)
        if found is None:
            raise ConfigError(f"no relay {name!r} in the grid")
        return found

    def relays_at(self, bus: str) -> tuple[Relay, ...]:
        return tuple(r for r in self.relays if r.bus == bus)

    def opposite(self, relay: Relay) -> Relay:
        return next(r for r in self.relays if r.line == relay.line and r is not relay)

    def neighbours(self, relay: Relay) -> tuple[Neighbour, ...]:
        """Opposite adjacent, then downstream same, then downstream opposite (line order)."""
        onward = [r for r in self.relays_at(relay.remote_bus) if r.line != relay.line]
        return (Neighbour(self.opposite(relay), OPPOSITE_ADJACENT),
                *(Neighbour(r, DOWNSTREAM_SAME) for r in onward),
                *(Neighbour(self.opposite(r), DOWNSTREAM_OPPOSITE) for r in onward))


def topology(config: Mapping[str, Any]) -> Topology:
    """Read buses, lines and sources; ConfigError naming the key for anything malformed."""
    buses = config.get("buses")
    lines = config.get("lines")
    if not isinstance(buses, Mapping) or not buses:
        raise ConfigError("'buses' must be a non-empty mapping")
    if not isinstance(lines, Mapping) or not lines:
        raise ConfigError("'lines' must be a non-empty mapping")
    numbers: dict[str, int] = {}
    for bus in buses:
        m = _BUS.fullmatch(str(bus))
        if m is None:
            raise ConfigError(f"bus name {bus!r} does not end in its number")
        numbers[str(bus)] = int(m.group(1))
    if len(set(numbers.values())) != len(numbers):
        raise ConfigError("two buses have the same number")
    relays: list[Relay] = []
    for line, spec in lines.items():
        if not isinstance(spec, Mapping):
            raise ConfigError(f"lines.{line} must be a mapping with 'from' and 'to'")
        ends = spec.get("from"), spec.get("to")
        for end in ends:
            if end not in numbers:
                raise ConfigError(f"lines.{line} names unknown bus {end!r}")
        if ends[0] == ends[1]:
            raise ConfigError(f"lines.{line} starts and ends at {ends[0]}")
        for here, there in (ends, ends[::-1]):
            name = f"R{numbers[here]}{numbers[there]}"
            if any(r.name == name for r in relays):
                raise ConfigError(f"relay name {name} occurs twice (lines.{line})")
            relays.append(Relay(name, len(relays) + 1, str(line), here, there))
    sources = []
    for source, spec in (config.get("sources") or {}).items():
        bus = spec.get("bus") if isinstance(spec, Mapping) else None
        if bus not in numbers:
            raise ConfigError(f"sources.{source} names unknown bus {bus!r}")
        sources.append((str(source), str(bus)))
    return Topology(tuple(numbers), numbers, tuple(relays), tuple(sources))
