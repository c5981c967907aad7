"""A DC line fault: pole-pole or pole-ground (TN-S), with resistance and position.

The fault point splits its line in two segments. Segment "a" runs from the line's `from`
bus to the fault, segment "b" from the fault to the `to` bus; each keeps its own breaker,
so the fault stays on the line side of both.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from ied.errors import UsageError
from ied.grid.topology import POLES


class FaultError(UsageError, ValueError):
    """A fault that cannot exist on this grid (unknown line, position outside 0-100 %):
    a scenario's mistake (exit 2)."""


class FaultKind(StrEnum):
    POLE_POLE = "pole_pole"      # R_f between the positive and negative conductors
    POLE_GROUND = "pole_ground"  # R_f from one conductor to PE; returns via the earthed midpoints


@dataclass(frozen=True, slots=True)
class Fault:
    kind: FaultKind
    line: str
    position_pct: float = 50.0   # from the line's `from` bus
    resistance_ohm: float = 0.0  # raised to model.min_fault_resistance_ohm when smaller
    pole: str = "+"              # the faulted conductor of a pole-ground fault

    def __post_init__(self) -> None:
        if not isinstance(self.kind, FaultKind):
            try:
                object.__setattr__(self, "kind", FaultKind(self.kind))
            except ValueError:
                kinds = ", ".join(k.value for k in FaultKind)
                raise FaultError(f"fault type {self.kind!r}: expected one of {kinds}") from None
        if not 0.0 <= self.position_pct <= 100.0:
            raise FaultError(f"fault position {self.position_pct} %: expected 0 to 100")
        if self.resistance_ohm < 0.0:
            raise FaultError(f"fault resistance {self.resistance_ohm} ohm: must not be negative")
        if self.pole not in POLES:
            raise FaultError(f"fault pole {self.pole!r}: expected '+' or '-'")

    def __str__(self) -> str:
        kind = "pole-pole" if self.kind is FaultKind.POLE_POLE else f"pole({self.pole})-ground"
        return (f"{kind} fault on {self.line} at {self.position_pct:g} % through "
                f"{self.resistance_ohm:g} ohm")

    def segment_lengths(self, length_km: float, min_km: float) -> tuple[float, float]:
        """Lengths of segments a and b; neither shorter than `min_km`."""
        a = length_km * self.position_pct / 100.0
        return max(a, min_km), max(length_km - a, min_km)
