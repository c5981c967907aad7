"""What a subscription is for, written into an ExtRef's `intAddr` as `key=value;...`.

The generator records each relay's neighbour roles (docs/design.md section 4) this way and the
relay reads them back from SCL: e.g. "role=opposite_adjacent;line=L12;sig=pickup". `intAddr`
is free text in the schema (xs:normalizedString) and meant for the subscriber's internal
address, which is what this is. Keys: role, sig, and where they apply line, relay, source.
"""

from __future__ import annotations

from collections.abc import Mapping

OPPOSITE_ADJACENT = "opposite_adjacent"      # Rji for relay Rij
DOWNSTREAM_SAME = "downstream_same"          # Rjk, every other line j-k at the far bus
DOWNSTREAM_OPPOSITE = "downstream_opposite"  # Rkj, the far ends of those lines
GRID_CONDITION = "grid_condition"            # a breaker or source state from the grid IED
MEASUREMENT = "measurement"                  # the relay's own current from its bus's MU
TRIP = "trip"                                # a relay trip, subscribed by the grid IED

NEIGHBOUR_ROLES = (OPPOSITE_ADJACENT, DOWNSTREAM_SAME, DOWNSTREAM_OPPOSITE)


def format_int_addr(tags: Mapping[str, str]) -> str:
    for key, value in tags.items():
        if not key or any(c in f"{key}{value}" for c in ";=") or value != value.strip():
            raise ValueError(f"intAddr tag {key}={value!r} cannot be written")
    return ";".join(f"{key}={value}" for key, value in tags.items())


def parse_int_addr(text: str | None) -> tuple[tuple[str, str], ...]:
    """The (key, value) pairs of an intAddr in our form; () for any other intAddr text."""
    if not text:
        return ()
    pairs = []
    for part in text.split(";"):
        key, sep, value = part.partition("=")
        if not sep or not key.strip():
            return ()
        pairs.append((key.strip(), value.strip()))
    return tuple(pairs)
