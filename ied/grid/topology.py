"""The microgrid description (configs/microgrid.yaml) as typed, validated data.

Everything the grid model knows about the grid comes from here: buses, lines, sources,
loads, the DC/DC stage, the cable constants, the relays (derived from the lines) and the
modelling parameters of the `model:` section.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol, TypeVar

import yaml

from ied.config_paths import GRID_DESCRIPTION
from ied.errors import UsageError

HIGH_SIDE = "hv"  # suffix of the terminal where lines land on a DC/DC stage's high side
POLES = ("+", "-")  # every terminal has a positive and a negative pole node (midpoint earthed)


class _HasName(Protocol):
    @property
    def name(self) -> str: ...


_T = TypeVar("_T", bound=_HasName)


class GridConfigError(UsageError, ValueError):
    """The grid description is missing a key or holds an inconsistent value (exit 2)."""


@dataclass(frozen=True, slots=True)
class Bus:
    name: str
    nominal_v: float  # pole to pole


@dataclass(frozen=True, slots=True)
class Line:
    name: str
    from_bus: str
    to_bus: str
    length_km: float


@dataclass(frozen=True, slots=True)
class Relay:
    """R<from><to>: at bus `bus`, on `line`, looking towards `remote_bus`."""

    name: str
    line: str
    bus: str
    remote_bus: str
    at_from_end: bool


@dataclass(frozen=True, slots=True)
class Source:
    name: str
    bus: str
    kind: str
    rating_w: float  # kW or kVA at unity power factor
    current_limit_pu: float


@dataclass(frozen=True, slots=True)
class DcDcStage:
    name: str
    bus: str
    high_side_v: float
    low_side_v: float
    rating_w: float
    current_limit_pu: float


@dataclass(frozen=True, slots=True)
class Load:
    name: str
    bus: str
    power_w: float


@dataclass(frozen=True, slots=True)
class ConverterParams:
    """How one kind of converter is modelled (the `model.converters` section)."""

    control: str                   # "voltage" (PI on its DC link) or "power"
    dc_link_energy_ms: float       # stored energy of the DC link / rating
    power_pu: float                # power set-point (MPP or dispatch), "power" control
    bandwidth_hz: float            # voltage loop natural frequency, "voltage" control
    damping: float
    uv_block_pu: float | None      # blocks below this DC voltage; None: rides through
    uv_restore_pu: float
    restart_ms: float
    restart_ramp_ms: float         # soft start of a power set-point after a restart
    ov_curtail_pu: tuple[float, float] | None  # power falls from full to zero across this band


@dataclass(frozen=True, slots=True)
class ModelParams:
    steps_per_second: int
    stray_capacitance_f: float
    leakage_resistance_ohm: float
    min_fault_resistance_ohm: float
    min_segment_km: float
    load_dc_link_energy_ms: float
    surge_clamp_pu: float
    converters: Mapping[str, ConverterParams]
    control_steps: int = 1         # network steps per converter control update


@dataclass(frozen=True, slots=True)
class Grid:
    name: str
    buses: tuple[Bus, ...]
    lines: tuple[Line, ...]
    sources: tuple[Source, ...]
    dcdc_stages: tuple[DcDcStage, ...]
    loads: tuple[Load, ...]
    resistance_ohm_per_km: float
    inductance_h_per_km: float
    coordination_ms: Mapping[str, float]
    model: ModelParams
    relays: tuple[Relay, ...]    # the stable relay order (see `derive_relays`)
    terminals: tuple[str, ...]   # every place with its own pole voltages (see below)

    def bus(self, name: str) -> Bus:
        return _named(self.buses, name, "bus")

    def line(self, name: str) -> Line:
        return _named(self.lines, name, "line")

    def source(self, name: str) -> Source:
        return _named(self.sources, name, "source")

    def relay(self, name: str) -> Relay:
        return _named(self.relays, name, "relay")

    def node_index(self, terminal: str, pole: str) -> int:
        """Index of a pole node: terminals in `terminals` order, + before -."""
        return 2 * self.terminals.index(terminal) + POLES.index(pole)

    def terminal_voltage(self, terminal: str) -> float:
        bus, _, side = terminal.partition(".")
        if side:
            return next(s.high_side_v for s in self.dcdc_stages if s.bus == bus)
        return self.bus(bus).nominal_v

    def line_terminal(self, line: Line, bus: str) -> str:
        """Where `line` lands at `bus`: the bus itself, or the high side of its DC/DC stage.

        A line between buses of different voltage runs at the higher one and lands on the
        high side of the DC/DC stage at the low-voltage bus (L47, L79 at B7).
        """
        other = line.to_bus if bus == line.from_bus else line.from_bus
        own_v, other_v = self.bus(bus).nominal_v, self.bus(other).nominal_v
        if own_v == other_v:
            return bus
        stages = {(s.bus, s.high_side_v) for s in self.dcdc_stages}
        if (bus, other_v) in stages:
            return f"{bus}.{HIGH_SIDE}"
        if (other, own_v) in stages:
            return bus
        raise GridConfigError(
            f"line {line.name}: joins {own_v:g} V and {other_v:g} V with no DC/DC stage")


def derive_relays(lines: tuple[Line, ...]) -> tuple[Relay, ...]:
    """Per line in file order, its from-end relay, then its to-end relay."""
    out: list[Relay] = []
    for line in lines:
        out.append(Relay(relay_name(line.from_bus, line.to_bus), line.name,
                         line.from_bus, line.to_bus, True))
        out.append(Relay(relay_name(line.to_bus, line.from_bus), line.name,
                         line.to_bus, line.from_bus, False))
    return tuple(out)


def relay_name(bus: str, remote_bus: str) -> str:
    """R12 for the relay at B1 looking to B2 (the paper's naming)."""
    return f"R{bus.removeprefix('B')}{remote_bus.removeprefix('B')}"


def _named(items: tuple[_T, ...], name: str, what: str) -> _T:
    for item in items:
        if item.name == name:
            return item
    raise KeyError(f"unknown {what} {name!r}")


def load_grid(path: Path | str | None = None) -> Grid:
    """Read and validate the grid description (by default the one ied.config_paths finds);
    GridConfigError names the offending key."""
    path = GRID_DESCRIPTION.find() if path is None else path
    try:
        text = Path(path).read_text()
    except OSError as exc:
        raise GridConfigError(f"cannot read {path}: {exc.strerror}") from exc
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise GridConfigError(f"{path}: not valid YAML ({exc.__class__.__name__})") from exc
    if not isinstance(data, Mapping):
        raise GridConfigError(f"{path}: expected a mapping at the top level")
    return grid_from_mapping(data)


def grid_from_mapping(data: Mapping[str, Any]) -> Grid:
    try:
        grid = _parse(data)
    except (KeyError, TypeError, ValueError, AttributeError) as exc:
        if isinstance(exc, GridConfigError):
            raise
        raise GridConfigError(f"grid description: bad or missing {exc}") from exc
    _validate(grid)
    return grid


def _parse(data: Mapping[str, Any]) -> Grid:
    cable = data["cable"]
    model = data["model"]
    buses = tuple(Bus(n, float(b["nominal_v"])) for n, b in data["buses"].items())
    lines = tuple(Line(n, str(v["from"]), str(v["to"]), float(v["length_km"]))
                  for n, v in data["lines"].items())
    stages = tuple(DcDcStage(n, str(v["bus"]), float(v["high_side_v"]), float(v["low_side_v"]),
                             1e3 * float(v["rating_kw"]), float(v["current_limit_pu"]))
                   for n, v in data.get("dcdc_stages", {}).items())
    converters = {
        kind: ConverterParams(
            control=str(p["control"]),
            dc_link_energy_ms=float(p["dc_link_energy_ms"]),
            power_pu=float(p.get("power_pu", 1.0)),
            bandwidth_hz=float(p.get("bandwidth_hz", 0.0)),
            damping=float(p.get("damping", 0.0)),
            uv_block_pu=None if p.get("uv_block_pu") is None else float(p["uv_block_pu"]),
            uv_restore_pu=float(p.get("uv_restore_pu", 0.0)),
            restart_ms=float(p.get("restart_ms", 0.0)),
            restart_ramp_ms=float(p.get("restart_ramp_ms", 0.0)),
            ov_curtail_pu=(None if p.get("ov_curtail_pu") is None
                           else (float(p["ov_curtail_pu"][0]), float(p["ov_curtail_pu"][1]))),
        )
        for kind, p in model["converters"].items()
    }
    return Grid(
        name=str(data["name"]),
        buses=buses,
        lines=lines,
        sources=tuple(
            Source(n, str(v["bus"]), str(v["kind"]),
                   1e3 * float(v.get("rating_kw", v.get("rating_kva"))),
                   float(v["current_limit_pu"]))
            for n, v in data["sources"].items()),
        dcdc_stages=stages,
        loads=tuple(Load(n, str(v["bus"]), 1e3 * float(v["kw"]))
                    for n, v in data["loads"].items()),
        resistance_ohm_per_km=float(cable["resistance_ohm_per_km"]),
        inductance_h_per_km=1e-3 * float(cable["inductance_mh_per_km"]),
        coordination_ms={k: float(v)
                         for k, v in data["protection"]["coordination_ms"].items()},
        model=ModelParams(
            steps_per_second=int(model["steps_per_second"]),
            stray_capacitance_f=1e-6 * float(model["stray_capacitance_uf"]),
            leakage_resistance_ohm=float(model["leakage_resistance_ohm"]),
            min_fault_resistance_ohm=float(model["min_fault_resistance_ohm"]),
            min_segment_km=float(model["min_segment_km"]),
            load_dc_link_energy_ms=float(model["load_dc_link_energy_ms"]),
            surge_clamp_pu=float(model["surge_clamp_pu"]),
            converters=converters,
            control_steps=int(model.get("control_steps", 1)),
        ),
        relays=derive_relays(lines),
        # The buses, then the high side of each DC/DC stage (where L47, L79 land).
        terminals=(*(b.name for b in buses), *(f"{s.bus}.{HIGH_SIDE}" for s in stages)),
    )


def _validate(grid: Grid) -> None:
    buses = {b.name for b in grid.buses}
    for line in grid.lines:
        for end in (line.from_bus, line.to_bus):
            if end not in buses:
                raise GridConfigError(f"line {line.name}: unknown bus {end}")
        if line.length_km <= 0:
            raise GridConfigError(f"line {line.name}: length must be positive")
        for end in (line.from_bus, line.to_bus):
            grid.line_terminal(line, end)
    for item in (*grid.sources, *grid.loads, *grid.dcdc_stages):
        if item.bus not in buses:
            raise GridConfigError(f"{item.name}: unknown bus {item.bus}")
    kinds = {s.kind for s in grid.sources} | ({"dcdc"} if grid.dcdc_stages else set())
    for kind in kinds - set(grid.model.converters):
        raise GridConfigError(f"model.converters: no parameters for converter kind {kind!r}")
    for kind, params in grid.model.converters.items():
        if params.control not in ("voltage", "power"):
            raise GridConfigError(f"model.converters.{kind}.control: {params.control!r}")
    for stage in grid.dcdc_stages:
        if stage.low_side_v != grid.bus(stage.bus).nominal_v:
            raise GridConfigError(f"{stage.name}: low_side_v {stage.low_side_v:g} V is not "
                                  f"the nominal voltage of {stage.bus}")
    if grid.dcdc_stages and grid.model.converters["dcdc"].control != "voltage":
        raise GridConfigError("model.converters.dcdc.control: a DC/DC stage holds its low "
                              "side voltage; it must be 'voltage'")
    names = [r.name for r in grid.relays]
    if len(set(names)) != len(names):
        raise GridConfigError("relay names are not unique")
    if 1.0 / grid.model.steps_per_second > 50e-6:
        raise GridConfigError("model.steps_per_second: the step must be 50 us or less")
    if grid.model.control_steps < 1:
        raise GridConfigError("model.control_steps: at least one network step per update")
