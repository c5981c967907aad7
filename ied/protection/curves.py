"""IDMT characteristics of Table II and eq. (2): t = T * (k / ((I/Is)^alpha - 1) + L).

The curves are standard constants, not grid data, so they live here as a library; the
paper's copy (configs/paper_tables.yaml) is what the tests check them against.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

TIME_MULTIPLIER_MIN = 0.025
TIME_MULTIPLIER_MAX = 1.5


def validate_time_multiplier(time_multiplier: float) -> float:
    """Return T unchanged if it is inside the paper's range [0.025, 1.5], else raise."""
    if not TIME_MULTIPLIER_MIN <= time_multiplier <= TIME_MULTIPLIER_MAX:
        raise ValueError(
            f"time multiplier T={time_multiplier!r} is outside "
            f"[{TIME_MULTIPLIER_MIN}, {TIME_MULTIPLIER_MAX}] (eq. (2))"
        )
    return time_multiplier


@dataclass(frozen=True, slots=True)
class IdmtCurve:
    """One row of Table II; `key` ("standard inverse/IEC") names it in configs and SCL."""

    name: str
    standard: str
    k: float
    alpha: float
    l_factor: float

    @property
    def key(self) -> str:
        return f"{self.name}/{self.standard}"

    def operate_time(self, current: float, pickup: float, time_multiplier: float) -> float:
        """Eq. (2) in seconds for a constant current; infinite at or below pickup."""
        validate_time_multiplier(time_multiplier)
        if pickup <= 0:
            raise ValueError(f"pickup must be positive, got {pickup!r} A")
        ratio = current / pickup
        if ratio <= 1.0:
            return math.inf
        denominator = ratio**self.alpha - 1.0
        if denominator <= 0.0:  # ratio so close to 1 that the power rounds to 1
            return math.inf
        return time_multiplier * (self.k / denominator + self.l_factor)


_TABLE_II = (
    IdmtCurve("short time inverse", "AREVA", 0.05, 0.04, 0.0),
    IdmtCurve("standard inverse", "IEC", 0.14, 0.02, 0.0),
    IdmtCurve("very inverse", "IEC", 1.5, 1.0, 0.0),
    IdmtCurve("extremely inverse", "IEC", 80.0, 2.0, 0.0),
    IdmtCurve("long time inverse", "AREVA", 120.0, 1.0, 0.0),
    IdmtCurve("short time inverse", "C02", 0.023, 0.02, 0.016),
    IdmtCurve("moderately inverse", "ANSI/IEEE", 0.051, 0.02, 0.011),
    IdmtCurve("long time inverse", "C02", 9.95, 2.0, 0.18),
    IdmtCurve("very inverse", "ANSI/IEEE", 19.61, 2.0, 0.49),
    IdmtCurve("extremely inverse", "ANSI/IEEE", 28.2, 2.0, 0.12),
    IdmtCurve("rectifier protection", "RECT", 45900.0, 5.6, 0.0),
)

CURVES: Mapping[str, IdmtCurve] = MappingProxyType({c.key: c for c in _TABLE_II})


def curve(key: str) -> IdmtCurve:
    """Look a curve up by its key, with the known keys in the error."""
    try:
        return CURVES[key]
    except KeyError:
        raise ValueError(f"unknown IDMT curve {key!r}; known: {', '.join(CURVES)}") from None
