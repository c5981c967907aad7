"""A scenario: what happens to the grid in one run, as plain data (YAML or a dict).

    name: pole-pole fault on L23 at 50 %, S3 out, R23 silent
    duration_ms: 200
    fault: {type: pole_pole, line: L23, position_pct: 50, resistance_ohm: 0.01,
            inception_ms: 20}              # pole_ground also takes pole: "+" or "-"
    outages: {lines: [], sources: [S3]}
    silenced_relays: [R23]                 # for the publisher: relays that stay mute
    expect:                                # what the whole fleet should do, for the report
      trips: {R32: 1, R12: 3}              # relay: rule of its first trip; nobody else trips
      breakers_open: [R32, R12]            # exactly these open

Only `duration_ms` is required. The fault position is measured from the line's `from` bus.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from ied.errors import UsageError
from ied.grid.faults import Fault, FaultError
from ied.grid.model import GridModel
from ied.grid.topology import Grid

_TOP_KEYS = {"name", "duration_ms", "fault", "outages", "silenced_relays", "expect"}
_EXPECT_KEYS = {"trips", "breakers_open"}
_FAULT_KEYS = {"type", "line", "position_pct", "resistance_ohm", "inception_ms", "pole"}
_OUTAGE_KEYS = {"lines", "sources"}


class ScenarioError(UsageError, ValueError):
    """A scenario that does not fit the grid or is malformed; the message is one line
    (exit 2)."""


@dataclass(frozen=True, slots=True)
class Scenario:
    name: str
    duration_s: float
    fault: Fault | None = None
    fault_inception_s: float = 0.0
    line_outages: tuple[str, ...] = ()
    source_outages: tuple[str, ...] = ()
    silenced_relays: tuple[str, ...] = ()
    expected_trips: Mapping[str, int] | None = None   # relay -> rule, for the whole fleet
    expected_breakers: frozenset[str] | None = None

    def build_model(self, grid: Grid, start_s: float = 0.0) -> GridModel:
        """A model at its steady state under the outages from model time `start_s`, with
        the fault scheduled `fault_inception_s` after it."""
        model = GridModel(grid, line_outages=self.line_outages,
                          source_outages=self.source_outages, start_s=start_s)
        if self.fault is not None:
            model.schedule_fault(self.fault, start_s + self.fault_inception_s)
        return model


def load_scenario(path: Path | str, grid: Grid) -> Scenario:
    try:
        data = yaml.safe_load(Path(path).read_text())
    except OSError as exc:
        raise ScenarioError(f"cannot read scenario {path}: {exc.strerror}") from exc
    except yaml.YAMLError as exc:
        raise ScenarioError(f"scenario {path}: not valid YAML") from exc
    return scenario_from_mapping(data, grid, default_name=Path(path).stem)


def scenario_from_mapping(data: Any, grid: Grid, default_name: str = "scenario") -> Scenario:
    """Validate a scenario against the grid's names; ScenarioError says what is wrong."""
    top = _mapping(data, "scenario", _TOP_KEYS)
    if "duration_ms" not in top:
        raise ScenarioError("scenario: duration_ms is required")
    duration = _number(top["duration_ms"], "duration_ms", positive=True) / 1e3
    outages = _mapping(top.get("outages", {}), "outages", _OUTAGE_KEYS)
    lines = _names(outages.get("lines", []), "outages.lines", {ln.name for ln in grid.lines})
    sources = _names(outages.get("sources", []), "outages.sources",
                     {s.name for s in grid.sources})
    silenced = _names(top.get("silenced_relays", []), "silenced_relays",
                      {r.name for r in grid.relays})
    fault, inception = None, 0.0
    if top.get("fault") is not None:
        spec = _mapping(top["fault"], "fault", _FAULT_KEYS)
        for key in ("type", "line"):
            if key not in spec:
                raise ScenarioError(f"fault: {key} is required")
        _names([spec["line"]], "fault.line", {ln.name for ln in grid.lines})
        inception = _number(spec.get("inception_ms", 0.0), "fault.inception_ms") / 1e3
        if inception > duration:
            raise ScenarioError("fault.inception_ms is after the end of the scenario")
        try:
            fault = Fault(spec["type"], str(spec["line"]),
                          _number(spec.get("position_pct", 50.0), "fault.position_pct"),
                          _number(spec.get("resistance_ohm", 0.0), "fault.resistance_ohm"),
                          str(spec.get("pole", "+")))
        except FaultError as exc:
            raise ScenarioError(f"fault: {exc}") from exc
    expect = _mapping(top.get("expect", {}), "expect", _EXPECT_KEYS)
    relays = {r.name for r in grid.relays}
    trips = None
    if "trips" in expect:
        given = _mapping(expect["trips"] or {}, "expect.trips", relays)
        if any(rule not in (1, 2, 3) for rule in given.values()):
            raise ScenarioError("expect.trips: each relay's rule must be 1, 2 or 3")
        trips = dict(given)
    breakers = None
    if "breakers_open" in expect:
        breakers = frozenset(_names(expect["breakers_open"] or [], "expect.breakers_open",
                                    relays))
    return Scenario(str(top.get("name", default_name)), duration, fault, inception,
                    lines, sources, silenced, trips, breakers)


def _mapping(value: Any, where: str, keys: set[str]) -> Mapping[str, Any]:
    if not isinstance(value, Mapping):
        raise ScenarioError(f"{where}: expected a mapping")
    unknown = sorted(set(value) - keys)
    if unknown:
        raise ScenarioError(f"{where}: unknown key {unknown[0]!r} "
                            f"(expected {', '.join(sorted(keys))})")
    return value


def _number(value: Any, where: str, positive: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ScenarioError(f"{where}: expected a number, got {value!r}")
    if value < 0 or (positive and value == 0):
        raise ScenarioError(f"{where}: must be {'positive' if positive else 'non-negative'}")
    return float(value)


def _names(value: Any, where: str, known: set[str]) -> tuple[str, ...]:
    if not isinstance(value, list | tuple):
        raise ScenarioError(f"{where}: expected a list of names")
    for name in value:
        if name not in known:
            raise ScenarioError(f"{where}: unknown name {name!r}")
    return tuple(str(n) for n in value)
