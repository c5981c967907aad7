"""The conventional scheme the paper compares against: a directional standard-inverse relay
with no communication, one pickup for every grid condition (the minimum of the whole
minimum-fault-current table, section II.A) and time grading by dt over the downstream relay.
Run its timer beside the adaptive machine on the same samples to compare operate times."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from ied.protection.curves import TIME_MULTIPLIER_MIN, curve, validate_time_multiplier
from ied.protection.groups import GridCondition
from ied.protection.timer import OperateTimer


@dataclass(frozen=True, slots=True)
class ConventionalSetting:
    pickup_a: float
    time_multiplier: float = TIME_MULTIPLIER_MIN
    curve: str = "standard inverse/IEC"

    def __post_init__(self) -> None:
        if self.pickup_a <= 0:
            raise ValueError(f"pickup must be positive, got {self.pickup_a!r} A")
        validate_time_multiplier(self.time_multiplier)
        curve(self.curve)

    @classmethod
    def from_table(
        cls,
        min_fault_a: Mapping[GridCondition, float],
        *,
        margin: float = 0.5,
        time_multiplier: float = TIME_MULTIPLIER_MIN,
        curve: str = "standard inverse/IEC",
    ) -> ConventionalSetting:
        """The single traditional setting: margin x the lowest minimum fault current."""
        if not min_fault_a:
            raise ValueError("no minimum fault currents to set the conventional pickup from")
        return cls(margin * min(min_fault_a.values()), time_multiplier, curve)

    def operate_time(self, current: float) -> float:
        """Eq. (2) for a constant current."""
        return curve(self.curve).operate_time(current, self.pickup_a, self.time_multiplier)

    def graded(self, current: float, downstream_time: float, grading: float) -> ConventionalSetting:
        """The same relay with T raised so that, at `current`, it operates `grading` (dt)
        after a downstream relay that takes `downstream_time`; never below the minimum T."""
        at_unit_multiplier = curve(self.curve).operate_time(current, self.pickup_a, 1.0)
        wanted = (downstream_time + grading) / at_unit_multiplier
        return ConventionalSetting(self.pickup_a, max(TIME_MULTIPLIER_MIN, wanted), self.curve)

    def timer(self, reset_time: float) -> OperateTimer:
        return OperateTimer(curve(self.curve), self.pickup_a, self.time_multiplier, reset_time)
