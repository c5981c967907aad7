"""Protection settings from the `protection:` section of configs/microgrid.yaml: the
components of eq. (1), the setting-group tolerance and the neighbour window. Times in the
file are milliseconds; everything here is seconds."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from ied.protection.curves import curve, validate_time_multiplier

_OPTIONAL = ("pickup_margin", "dropoff_ratio")  # keys the config may add; defaults below


@dataclass(frozen=True, slots=True)
class CoordinationTimes:
    """Eq. (1): dt_min = t_TR + t_CBop + t_Arc + t_reset (seconds)."""

    trip_relay: float
    cb_operation: float
    arc_extinction: float
    relay_reset: float

    def __post_init__(self) -> None:
        for name in ("trip_relay", "cb_operation", "arc_extinction", "relay_reset"):
            if getattr(self, name) < 0:
                raise ValueError(f"coordination time {name} must not be negative")

    @property
    def dt(self) -> float:
        """The coordination delay of rule 2."""
        return self.trip_relay + self.cb_operation + self.arc_extinction + self.relay_reset

    @property
    def clearing(self) -> float:
        """Trip command to arc extinguished: how long after its trip a breaker clears."""
        return self.trip_relay + self.cb_operation + self.arc_extinction


@dataclass(frozen=True, slots=True)
class ProtectionSettings:
    """Everything the relay logic takes from configuration, in SI units."""

    coordination: CoordinationTimes
    setting_group_tolerance: float = 0.10
    neighbour_window: float = 0.0005
    default_curve: str = "standard inverse/IEC"
    time_multiplier: float = 0.025
    pickup_margin: float = 0.5
    dropoff_ratio: float = 0.95
    trip_seal_in: float = 0.05   # a trip is held at least this long, or till the breaker opens

    def __post_init__(self) -> None:
        curve(self.default_curve)
        validate_time_multiplier(self.time_multiplier)
        if not 0 < self.setting_group_tolerance < 1:
            raise ValueError("setting_group_tolerance must be in (0, 1)")
        if self.neighbour_window < 0:
            raise ValueError("neighbour_window must not be negative")
        if not 0 < self.pickup_margin <= 1:
            raise ValueError("pickup_margin must be in (0, 1]")
        if not 0 < self.dropoff_ratio <= 1:
            raise ValueError("dropoff_ratio must be in (0, 1]")
        if self.trip_seal_in < 0:
            raise ValueError("trip_seal_in must not be negative")

    @classmethod
    def from_mapping(cls, section: Mapping[str, Any]) -> ProtectionSettings:
        """Build from the YAML `protection:` mapping; a missing key is a ValueError."""
        try:
            ms = section["coordination_ms"]
            coordination = CoordinationTimes(
                trip_relay=float(ms["t_trip_relay"]) / 1000,
                cb_operation=float(ms["t_cb_operation"]) / 1000,
                arc_extinction=float(ms["t_arc_extinction"]) / 1000,
                relay_reset=float(ms["t_relay_reset"]) / 1000,
            )
            optional = {k: float(section[k]) for k in _OPTIONAL if k in section}
            if "trip_seal_in_ms" in section:
                optional["trip_seal_in"] = float(section["trip_seal_in_ms"]) / 1000
            return cls(
                coordination=coordination,
                setting_group_tolerance=float(section["setting_group_tolerance"]),
                neighbour_window=float(section["neighbour_window_ms"]) / 1000,
                default_curve=str(section["default_curve"]),
                time_multiplier=float(section["time_multiplier"]),
                **optional,
            )
        except KeyError as exc:
            raise ValueError(f"protection settings: missing key {exc.args[0]!r}") from None
        except (TypeError, ValueError) as exc:
            raise ValueError(f"protection settings: {exc}") from None
