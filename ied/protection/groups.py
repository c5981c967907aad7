"""Setting groups from a table of minimum fault currents per grid condition (section II.A).

The paper's rule: conditions whose minimum fault currents differ by less than 10% share a
group. For R12 it turns that into fixed-width bins counted down from the highest minimum
fault current: 10% of 881.5 A is 88.15 A, rounded *down* to a 5 A step gives 85 A, and
85 A bins from 881.5 A give seven groups for Table III. Rounding down keeps every group
narrower than the 10% bound. So, generally, for any relay:

    width  = floor(tolerance * Imax / step) * step        (or an explicit width)
    group g covers (Imax - g*width, Imax - (g-1)*width]   (g = 1 holds Imax itself)

Bins that no condition falls into are dropped and the rest numbered 1..N without gaps, as
IEC 61850 setting groups (sGroup) must be. Each group's pickup (StrVal) is its lower bound
times a margin <= 1 (0.5 by default: "half the minimum fault current", section II.A), so it
stays below every minimum fault current in the group. A condition the table lacks selects
the most sensitive group (lowest pickup), among those above the load floors (below).

Load floors: a condition may also carry the current the relay must not pick up on in it
(its load, and what flows after a fault that led to it was cleared). A group's pickup is
raised to the highest floor among its members. A condition whose minimum fault current does
not exceed its floor, or whose floor lies above its group's lower bound, is one in which
the relay cannot tell its zone's fault from load: it is kept in the map as "blind" and
selects the most sensitive group whose pickup clears its floor. Where no group does so
within the tolerance, up to MAX_BLIND_GROUPS groups are added at such floors, chosen to raise the
pickups over the floors the least (`blind_pickups`). The relay
stays quiet on load, and still sees the fault current that rises above its floor.

Currents are setting steps of 0.01 A and time multipliers of 0.005, as a relay takes them:
the derived file is then the same on every machine.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

from ied.protection.curves import curve as lookup_curve
from ied.protection.curves import validate_time_multiplier

_SLACK_A = 1e-6  # rounding allowance when bounds read back from a file are checked
AMPS_STEP = 0.01  # setting step of every current (StrVal, bounds, table values)
MAX_BLIND_GROUPS = 5  # at most this many groups added for conditions the relay is blind in
TIME_MULTIPLIER_STEP = 0.005


def to_step(value: float, step: float = AMPS_STEP) -> float:
    """The nearest setting step, printed without binary noise (408.1, not 408.0999...)."""
    return round(round(value / step) * step, 10)


def step_up(value: float, step: float = AMPS_STEP) -> float:
    """The smallest setting step at or above `value`."""
    return round(math.ceil(value / step - 1e-9) * step, 10)


@dataclass(frozen=True, slots=True)
class GridCondition:
    """Lines and sources out of service, as the grid-condition GOOSE delivers them."""

    lines_out: frozenset[str] = frozenset()
    sources_out: frozenset[str] = frozenset()

    def __post_init__(self) -> None:
        object.__setattr__(self, "lines_out", frozenset(self.lines_out))
        object.__setattr__(self, "sources_out", frozenset(self.sources_out))

    @classmethod
    def of(cls, lines: Iterable[str] = (), sources: Iterable[str] = ()) -> GridCondition:
        return cls(frozenset(lines), frozenset(sources))

    def __str__(self) -> str:
        out = sorted(self.lines_out) + sorted(self.sources_out)
        return " + ".join(f"{name} out" for name in out) or "all in service"

    def to_dict(self) -> dict[str, list[str]]:
        return {"lines_out": sorted(self.lines_out), "sources_out": sorted(self.sources_out)}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> GridCondition:
        return cls.of(data.get("lines_out", ()), data.get("sources_out", ()))


@dataclass(frozen=True, slots=True)
class SettingGroup:
    """One IEC 61850 setting group of a PTOC: sGroup number, StrVal, TmMult, curve."""

    number: int
    lower_a: float
    upper_a: float
    pickup_a: float
    time_multiplier: float
    curve: str

    def __post_init__(self) -> None:
        if self.number < 1:
            raise ValueError(f"setting group number must be >= 1, got {self.number}")
        if not self.lower_a < self.upper_a:
            raise ValueError(f"group {self.number}: lower bound must be below upper bound")
        if not 0 < self.pickup_a <= self.lower_a:
            raise ValueError(
                f"group {self.number}: pickup {self.pickup_a} A must be positive and at most "
                f"the group's lower bound {self.lower_a} A"
            )
        validate_time_multiplier(self.time_multiplier)
        lookup_curve(self.curve)

    def to_dict(self) -> dict[str, Any]:
        return {
            "sGroup": self.number,
            "lower_a": self.lower_a,
            "upper_a": self.upper_a,
            "StrVal": self.pickup_a,
            "TmMult": self.time_multiplier,
            "curve": self.curve,
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> SettingGroup:
        return cls(
            number=int(data["sGroup"]),
            lower_a=float(data["lower_a"]),
            upper_a=float(data["upper_a"]),
            pickup_a=float(data["StrVal"]),
            time_multiplier=float(data["TmMult"]),
            curve=str(data["curve"]),
        )


@dataclass(frozen=True, slots=True)
class SelectionEntry:
    """One cell of the minimum-fault-current table and the group it selects."""

    condition: GridCondition
    min_fault_a: float
    group: int
    floor_a: float = 0.0   # the relay must not pick up on this much in the condition
    blind: bool = False    # no pickup both clears the floor and sees the zone's fault

    def to_dict(self) -> dict[str, Any]:
        return {**self.condition.to_dict(), "min_fault_a": self.min_fault_a,
                "floor_a": self.floor_a, "blind": self.blind, "sGroup": self.group}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> SelectionEntry:
        return cls(GridCondition.from_dict(data), float(data["min_fault_a"]), int(data["sGroup"]),
                   float(data.get("floor_a", 0.0)), bool(data.get("blind", False)))


@dataclass(frozen=True)
class SettingGroups:
    """A relay's setting groups and the grid-condition -> group map beside them."""

    relay: str
    width_a: float
    groups: tuple[SettingGroup, ...]
    selection: tuple[SelectionEntry, ...]
    _by_condition: dict[GridCondition, int] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        numbers = [g.number for g in self.groups]
        if numbers != list(range(1, len(numbers) + 1)):
            raise ValueError(f"{self.relay}: setting groups must be numbered 1..N, got {numbers}")
        by_condition: dict[GridCondition, int] = {}
        for entry in self.selection:
            if entry.condition in by_condition:
                raise ValueError(f"{self.relay}: condition {entry.condition} listed twice")
            if not 1 <= entry.group <= len(self.groups):
                raise ValueError(f"{self.relay}: {entry.condition} selects no group {entry.group}")
            group = self.groups[entry.group - 1]
            if group.pickup_a < entry.floor_a - _SLACK_A:
                raise ValueError(
                    f"{self.relay}: {entry.condition} needs a pickup of at least "
                    f"{entry.floor_a} A; group {group.number} picks up at {group.pickup_a} A"
                )
            if not entry.blind and not (
                    group.lower_a - _SLACK_A < entry.min_fault_a <= group.upper_a + _SLACK_A):
                raise ValueError(
                    f"{self.relay}: {entry.condition} ({entry.min_fault_a} A) lies outside "
                    f"group {group.number} ({group.lower_a}, {group.upper_a}] A"
                )
            by_condition[entry.condition] = entry.group
        object.__setattr__(self, "_by_condition", by_condition)

    def group(self, number: int) -> SettingGroup:
        if not 1 <= number <= len(self.groups):
            raise ValueError(f"{self.relay}: no setting group {number}")
        return self.groups[number - 1]

    @property
    def fallback(self) -> SettingGroup:
        """The most sensitive group (lowest pickup), for conditions the table lacks."""
        return min(self.groups, key=lambda g: (g.pickup_a, -g.number))

    def select(self, condition: GridCondition) -> SettingGroup:
        """The condition's group; for one the table lacks, the most sensitive group that
        still clears the load floors of every listed condition it contains (a double line
        outage after a backup trip carries at least the load of each single one)."""
        number = self._by_condition.get(condition)
        if number is not None:
            return self.groups[number - 1]
        floor = max((e.floor_a for e in self.selection
                     if e.condition.lines_out <= condition.lines_out
                     and e.condition.sources_out <= condition.sources_out), default=0.0)
        fits = [g for g in self.groups if g.pickup_a >= floor - _SLACK_A]
        if not fits:
            return max(self.groups, key=lambda g: (g.pickup_a, -g.number))
        return min(fits, key=lambda g: (g.pickup_a, -g.number))

    def members(self, number: int) -> tuple[SelectionEntry, ...]:
        """The conditions whose zone faults the group is set to see (blind ones left out)."""
        return tuple(e for e in self.selection if e.group == number and not e.blind)

    @property
    def blind(self) -> tuple[SelectionEntry, ...]:
        """Conditions in which this relay cannot tell its zone's fault from load."""
        return tuple(e for e in self.selection if e.blind)

    def to_dict(self) -> dict[str, Any]:
        return {
            "relay": self.relay,
            "width_a": self.width_a,
            "groups": [g.to_dict() for g in self.groups],
            "selection": [e.to_dict() for e in self.selection],
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> SettingGroups:
        """Inverse of to_dict; malformed data raises ValueError."""
        try:
            return cls(
                relay=str(data["relay"]),
                width_a=float(data["width_a"]),
                groups=tuple(SettingGroup.from_dict(g) for g in data["groups"]),
                selection=tuple(SelectionEntry.from_dict(e) for e in data["selection"]),
            )
        except KeyError as exc:
            raise ValueError(f"setting groups: missing key {exc.args[0]!r}") from None
        except TypeError as exc:
            raise ValueError(f"setting groups: {exc}") from None


def group_width(highest_min_fault_a: float, tolerance: float, step: float = 5.0) -> float:
    """tolerance x the highest minimum fault current, rounded down to `step` (881.5 -> 85)."""
    width = math.floor(tolerance * highest_min_fault_a / step + 1e-9) * step
    if width <= 0:
        raise ValueError(
            f"{tolerance:.0%} of {highest_min_fault_a} A rounds down to no {step} A step; "
            "give the group width explicitly"
        )
    return width


def derive_setting_groups(
    relay: str,
    min_fault_a: Mapping[GridCondition, float],
    *,
    floors: Mapping[GridCondition, float] | None = None,
    tolerance: float = 0.10,
    width: float | None = None,
    step: float = 5.0,
    margin: float = 0.5,
    curve: str = "standard inverse/IEC",
    time_multiplier: float = 0.025,
) -> SettingGroups:
    """Bin the table's minimum fault currents into setting groups (module docstring)."""
    if not min_fault_a:
        raise ValueError(f"{relay}: no minimum fault currents to derive setting groups from")
    if not 0 < margin <= 1:
        raise ValueError(f"pickup margin must be in (0, 1], got {margin!r}")
    bad = [str(c) for c, v in min_fault_a.items() if not (math.isfinite(v) and v > 0)]
    if bad:
        raise ValueError(f"{relay}: minimum fault currents must be positive: {', '.join(bad)}")
    if width is not None and width <= 0:
        raise ValueError(f"group width must be positive, got {width!r} A")
    faults = {c: to_step(v) for c, v in min_fault_a.items()}
    floor = {c: step_up((floors or {}).get(c, 0.0)) for c in faults}
    multiplier = to_step(time_multiplier, TIME_MULTIPLIER_STEP)
    seen = {c: v for c, v in faults.items() if v > floor[c]}
    while True:  # drop the conditions whose floor their bin's lower bound cannot clear
        bins, width_a = _bins(seen, tolerance, width, step)
        lost = [c for c, (_, lower, _) in bins.items() if floor[c] > lower]
        if not lost:
            break
        for c in lost:
            del seen[c]
    groups: list[SettingGroup] = []
    number_of: dict[int, int] = {}
    for b in sorted({b for b, _, _ in bins.values()}):
        members = [c for c, (x, _, _) in bins.items() if x == b]
        _, lower, upper = bins[members[0]]
        pickup = min(lower, max(step_up(margin * lower), *(floor[c] for c in members)))
        number_of[b] = len(groups) + 1
        groups.append(SettingGroup(len(groups) + 1, lower, upper, pickup, multiplier, curve))
    choice = {c: number_of[bins[c][0]] for c in seen}
    blind = [c for c in faults if c not in seen]
    unmet = sorted({floor[c] for c in blind
                    if not any(floor[c] <= g.pickup_a <= floor[c] * (1 + tolerance)
                               for g in groups)})
    for pickup in blind_pickups(unmet, MAX_BLIND_GROUPS):
        groups.append(SettingGroup(len(groups) + 1, pickup, pickup + width_a, pickup,
                                   multiplier, curve))
    for c in blind:
        fits = [g for g in groups if g.pickup_a >= floor[c]]
        choice[c] = min(fits, key=lambda g: (g.pickup_a, g.number)).number
    selection = tuple(
        SelectionEntry(c, v, choice[c], floor[c], c not in seen)
        for c, v in sorted(faults.items(), key=lambda item: (-item[1], str(item[0])))
    )
    return SettingGroups(relay, width_a, tuple(groups), selection)


def blind_pickups(floors: list[float], most: int) -> list[float]:
    """Pickups for the ascending floors no group meets, at most `most` of them: the split
    of the floors into runs, each run set at its highest floor, that least raises pickups
    over floors (the sum of pickup / floor - 1). A low floor far from the others keeps a
    group of its own: a relay that needs 52 A is not set at 844 A because its 844 A
    conditions are more numerous."""
    if not floors:
        return []
    n, most = len(floors), min(most, len(floors))
    inverse_sums = [0.0]
    for value in floors:
        inverse_sums.append(inverse_sums[-1] + 1.0 / value)

    def excess(i: int, j: int) -> float:  # floors[i..j] set at floors[j]
        return floors[j] * (inverse_sums[j + 1] - inverse_sums[i]) - (j - i + 1)

    # best[runs][j]: (least excess of the first j floors in `runs` runs, where the last began)
    best = [[(math.inf, 0)] * (n + 1) for _ in range(most + 1)]
    best[0][0] = (0.0, 0)
    for runs in range(1, most + 1):
        for j in range(runs, n + 1):
            best[runs][j] = min((best[runs - 1][i][0] + excess(i, j - 1), i)
                                for i in range(runs - 1, j))
    runs = min(range(1, most + 1), key=lambda k: (best[k][n][0], k))
    pickups, j = [], n
    for k in range(runs, 0, -1):
        pickups.append(floors[j - 1])
        j = best[k][j][1]
    return pickups[::-1]


def _bins(faults: Mapping[GridCondition, float], tolerance: float, width: float | None,
          step: float) -> tuple[dict[GridCondition, tuple[int, float, float]], float]:
    """Per condition: (bin, lower, upper) of the fixed-width bins down from the highest."""
    if not faults:
        return {}, width or step
    top = max(faults.values())
    width_a = group_width(top, tolerance, step) if width is None else width
    bins = {c: math.floor((top - v) / width_a) + 1 for c, v in faults.items()}
    out = {}
    for c, b in bins.items():
        upper = to_step(top - (b - 1) * width_a)
        lower = to_step(top - b * width_a)
        if lower <= 0:  # the last bin reaches 0 A: it ends below its own smallest member
            lower = to_step((1 - tolerance) * min(v for x, v in faults.items() if bins[x] == b))
        out[c] = (b, lower, upper)
    return out, width_a


def min_fault_table(data: Mapping[str, Any]) -> dict[GridCondition, float]:
    """Table III in its YAML shape: `columns` (source out, "none") and `rows` (line out ->
    one value per column, null for N/D). N/D cells are left out."""
    try:
        columns = list(data["columns"])
        rows = data["rows"]
    except (KeyError, TypeError):
        raise ValueError("minimum fault table needs `columns` and `rows`") from None
    table: dict[GridCondition, float] = {}
    for line, values in rows.items():
        if len(values) != len(columns):
            raise ValueError(f"row {line}: {len(values)} values for {len(columns)} columns")
        for source, value in zip(columns, values, strict=True):
            if value is not None:
                sources = () if source == "none" else (source,)
                table[GridCondition.of((line,), sources)] = float(value)
    return table
