"""Which neighbour plays which part in the Fig. 7 rules. The roles follow from topology and
reach the relay through SCL; for R12: opposite adjacent R21, downstream same-direction
R23, R24, R25, and their far ends R32, R42, R52 as downstream opposite-direction relays."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True, slots=True)
class NeighbourRoles:
    """`downstream_same[i]` and `downstream_opposite[i]` sit at the two ends of one line."""

    opposite_adjacent: str
    downstream_same: tuple[str, ...] = ()
    downstream_opposite: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "downstream_same", tuple(self.downstream_same))
        object.__setattr__(self, "downstream_opposite", tuple(self.downstream_opposite))
        if len(self.downstream_same) != len(self.downstream_opposite):
            raise ValueError(
                "each downstream same-direction relay needs its opposite-direction partner: "
                f"{self.downstream_same} vs {self.downstream_opposite}"
            )
        names = [self.opposite_adjacent, *self.downstream_same, *self.downstream_opposite]
        if len(set(names)) != len(names):
            raise ValueError(f"a neighbour may play only one role: {names}")

    @property
    def pairs(self) -> tuple[tuple[str, str], ...]:
        """(downstream same, downstream opposite) per downstream line, e.g. (R23, R32)."""
        return tuple(zip(self.downstream_same, self.downstream_opposite, strict=True))

    @property
    def names(self) -> frozenset[str]:
        return frozenset((self.opposite_adjacent, *self.downstream_same,
                          *self.downstream_opposite))
