"""The time-domain DC microgrid model: `GridModel.step()` advances model time by one step.

Pure: no clocks, no I/O; time is the step count times dt. A change of switching state
(breaker, source outage, fault) selects another network, discretised once and cached; a
step is then the converters' control law and one matrix-vector product that gives both
the next state and the relay currents.

DC-link limits: a converter's DC link cannot reverse its polarity, because the converter's
diodes then conduct. After each step a pole voltage of a node with a DC link that has
crossed zero is set back to zero: the diodes took the current that would have reversed it
(its inductors keep their current, which now freewheels). Likewise a DC link does not rise
above `model.surge_clamp_pu`: its surge arrester takes the current (an ideal breaker that
chops a line current would otherwise ring the bus up without bound).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ied.errors import UsageError
from ied.grid.circuit import (
    FAULT_TERMINAL,
    FROM_SIDE,
    TO_SIDE,
    WHOLE,
    Network,
    Switching,
    build_network,
)
from ied.grid.converters import ControlState, Converters
from ied.grid.discrete import zoh
from ied.grid.faults import Fault
from ied.grid.steady import operating_point
from ied.grid.topology import POLES, Grid

_CACHE_SIZE = 64

FloatArray = NDArray[np.float64]


class GridModelError(UsageError, ValueError):
    """An unknown breaker, source or line name, or a step that is not a whole multiple:
    names and steps come from configuration (exit 2)."""


class GridSample(NamedTuple):
    """What the measurements read after a step."""

    time_s: float
    relay_currents: FloatArray  # (relays, 2): forward current on the + and - conductor
    bus_voltages: FloatArray    # (buses, 2): + and - pole to the earthed midpoint

    @property
    def relay_current(self) -> FloatArray:
        """Per relay, the pole current of larger magnitude (sign kept)."""
        pos, neg = self.relay_currents[:, 0], self.relay_currents[:, 1]
        return np.where(np.abs(pos) >= np.abs(neg), pos, neg)


@dataclass(frozen=True, slots=True)
class PowerBalance:
    """Instantaneous powers; in steady state sources = loads + losses."""

    sources_w: dict[str, float]  # per converter, into the network (a DC/DC stage: net)
    loads_w: dict[str, float]
    line_losses_w: float
    shunt_losses_w: float        # insulation leakage and fault resistance

    @property
    def mismatch_w(self) -> float:
        return (sum(self.sources_w.values()) - sum(self.loads_w.values())
                - self.line_losses_w - self.shunt_losses_w)


@dataclass(frozen=True, slots=True)
class ModelSnapshot:
    """Everything `GridModel.restore` needs to go back to a moment (opaque)."""

    switching: Switching
    z: FloatArray
    n: int
    control: ControlState
    step: int
    pending: tuple[int, Fault] | None


@dataclass(frozen=True, slots=True)
class _Discrete:
    network: Network
    step: FloatArray      # [[Ad, Bd], [C Ad, C Bd]]: [x; u] -> [next x; relay currents]
    outputs: FloatArray   # C: state -> relay currents (2 per relay)
    clamp_low: FloatArray    # per terminal node, signed: the DC-link limits of its pole
    clamp_high: FloatArray   # (0 and the arrester level); +-inf where there is no DC link


class GridModel:
    """The grid of `grid`, started at its steady operating point for the given outages.

    Line outages open both breakers of the line; a source outage disconnects the
    converter and its DC-link capacitor. `start_s` is the model time it starts at: a
    programme of scenarios puts each one's steady state on the clock where it begins.
    """

    def __init__(self, grid: Grid, *, line_outages: Iterable[str] = (),
                 source_outages: Iterable[str] = (),
                 open_breakers: Iterable[str] = (), start_s: float = 0.0) -> None:
        self.grid = grid
        self.dt = 1.0 / grid.model.steps_per_second
        # The converters' control law runs every `control_steps` network steps (its own
        # sample time); the network is integrated exactly at every step in between.
        self.control_steps = grid.model.control_steps
        self.converters = Converters(grid, self.dt * self.control_steps)
        self._held: dict[tuple[int, int], tuple[_Discrete, FloatArray]] = {}
        self.relay_names = tuple(r.name for r in grid.relays)
        self.bus_names = tuple(b.name for b in grid.buses)
        self.source_names = tuple(s.name for s in grid.sources)
        source_outages = tuple(source_outages)
        breakers = set(open_breakers)
        for line in line_outages:
            breakers |= set(self.line_breakers(line))
        self._check(breakers, self.relay_names, "breaker")
        self._check(source_outages, self.source_names, "source")
        self._switching = Switching(frozenset(breakers), frozenset(source_outages))
        self._cache: dict[Switching, _Discrete] = {}
        self._n_terminal_nodes = 2 * len(grid.terminals)
        self._n_bus_nodes = 2 * len(self.bus_names)  # the buses' nodes come first
        self._system = self._discrete(self._switching)
        enabled = self._enabled()
        x, currents = operating_point(self._system.network, self.converters, enabled)
        self._control = self.converters.initial_state(currents, enabled)
        self._ports = self.converters.node
        self._load_state(x)
        self._step = round(start_s / self.dt)
        self._pending: tuple[int, Fault] | None = None

    # --- time -------------------------------------------------------------------------

    @property
    def time_s(self) -> float:
        return self._step * self.dt

    def steps_per_sample(self, samples_per_second: float) -> int:
        """Steps per output sample; the sample period must be a whole number of steps."""
        ratio = self.grid.model.steps_per_second / samples_per_second
        if ratio < 1 or abs(ratio - round(ratio)) > 1e-9:
            raise GridModelError(f"{samples_per_second:g} samples/s is not a whole divisor "
                                 f"of {self.grid.model.steps_per_second} steps/s")
        return round(ratio)

    def step(self) -> GridSample:
        """Advance by dt and return the measurements at the new time."""
        return self._sample(self._advance())

    def advance(self, steps: int) -> GridSample:
        """Advance by `steps` steps (each one integrated) and return the measurements after
        the last: one sample period of the publisher in one call. The steps between two
        control updates are taken as one product of the held-input propagator."""
        relay_rows = None
        remaining = steps
        while remaining:
            phase = self._step % self.control_steps
            chunk = min(remaining, self.control_steps - phase)
            if self._pending is not None:
                chunk = min(chunk, max(1, self._pending[0] - self._step))
            if phase == 0 or chunk == 1:
                relay_rows = self._advance()
                remaining -= 1
            else:
                relay_rows = self._advance_held(chunk)
                remaining -= chunk
        assert relay_rows is not None, "advance() needs at least one step"
        return self._sample(relay_rows)

    def _advance(self) -> FloatArray:
        if self._pending is not None and self._step >= self._pending[0]:
            fault = self._pending[1]
            self._pending = None
            self.apply_fault(fault)
        z, n = self._z, self._n
        if self._step % self.control_steps == 0:
            z[n:] = self.converters.step(self._control, z[self._ports])
        w = self._system.step.dot(z)
        z[:n] = w[:n]
        _clamp_dc_links(z[: self._n_terminal_nodes], self._system)
        self._step += 1
        return w[n:]

    def _advance_held(self, steps: int) -> FloatArray:
        """`steps` network steps with the converter currents held, as one product."""
        key = (id(self._system), steps)
        cached = self._held.get(key)
        if cached is None or cached[0] is not self._system:
            s, n = self._system.step, self._n
            ad, bd = s[:n, :n], s[:n, n:]
            power, inputs = np.eye(n), np.zeros_like(bd)
            for _ in range(steps):
                inputs = ad @ inputs + bd
                power = ad @ power
            top = np.hstack([power, inputs])
            cached = (self._system, np.vstack([top, self._system.outputs @ top]))
            self._held[key] = cached
        z, n = self._z, self._n
        w = cached[1].dot(z)
        z[:n] = w[:n]
        _clamp_dc_links(z[: self._n_terminal_nodes], self._system)
        self._step += steps
        return w[n:]

    def sample(self) -> GridSample:
        """The measurements at the present time, without stepping."""
        return self._sample(self._system.outputs.dot(self._z[: self._n]))

    def _sample(self, relay_rows: FloatArray) -> GridSample:
        return GridSample(self._step * self.dt, relay_rows.reshape(-1, 2),
                          self._z[: self._n_bus_nodes].reshape(-1, 2).copy())

    # --- switching --------------------------------------------------------------------

    @property
    def fault(self) -> Fault | None:
        return self._switching.fault

    def apply_fault(self, fault: Fault) -> None:
        """Fault inception now (replacing any fault present)."""
        self._switch(replace(self._switching, fault=fault))

    def schedule_fault(self, fault: Fault, at_s: float) -> None:
        """Fault inception at model time `at_s` (on the first step at or after it)."""
        self._pending = (max(self._step, int(np.ceil(at_s / self.dt - 1e-9))), fault)

    def clear_fault(self) -> None:
        self._switch(replace(self._switching, fault=None))

    def line_breakers(self, line: str) -> tuple[str, str]:
        """The breakers (relay names) at the `from` and `to` ends of a line."""
        names = tuple(r.name for r in self.grid.relays if r.line == line)
        if len(names) != 2:
            raise GridModelError(f"unknown line {line!r}")
        return names[0], names[1]

    def breaker_closed(self, name: str) -> bool:
        self._check([name], self.relay_names, "breaker")
        return name not in self._switching.open_breakers

    @property
    def breakers(self) -> dict[str, bool]:
        """Breaker positions in relay order: True = closed."""
        return {n: n not in self._switching.open_breakers for n in self.relay_names}

    def open_breaker(self, name: str) -> None:
        """Open the breaker at relay `name`'s end of its line: its segment stops conducting."""
        self._check([name], self.relay_names, "breaker")
        s = self._switching
        self._switch(replace(s, open_breakers=s.open_breakers | {name}))

    def close_breaker(self, name: str) -> None:
        self._check([name], self.relay_names, "breaker")
        s = self._switching
        self._switch(replace(s, open_breakers=s.open_breakers - {name}))

    @property
    def sources_in_service(self) -> dict[str, bool]:
        return {n: n not in self._switching.sources_out for n in self.source_names}

    def disconnect_source(self, name: str) -> None:
        self._check([name], self.source_names, "source")
        s = self._switching
        self._switch(replace(s, sources_out=s.sources_out | {name}))

    def connect_source(self, name: str) -> None:
        self._check([name], self.source_names, "source")
        s = self._switching
        self._switch(replace(s, sources_out=s.sources_out - {name}))

    def what_if(self, faults: Sequence[Fault], relays: Sequence[str]) -> FaultBatch:
        """Run several faults from the present state side by side (the model is unchanged).

        Member k watches relay `relays[k]`. For sweeps: one step serves every member.
        """
        return FaultBatch(self, faults, relays)

    def snapshot(self) -> ModelSnapshot:
        return ModelSnapshot(self._switching, self._z.copy(), self._n, self._control.copy(),
                             self._step, self._pending)

    def restore(self, snap: ModelSnapshot) -> None:
        """Return to a snapshot of this model (what-if runs from one operating point)."""
        self._switching, self._system = snap.switching, self._discrete(snap.switching)
        self._control = snap.control.copy()
        self._load_state(snap.z[: snap.n])
        self._step, self._pending = snap.step, snap.pending

    # --- inspection -------------------------------------------------------------------

    def converter_status(self) -> dict[str, str]:
        """Per converter: "running", "out", "blocked" (self-protection, both poles) or
        "blocked +" / "blocked -" (one pole)."""
        c = self._control
        status = {}
        for k, name in enumerate(self.converters.names):
            poles = [pole for u, (conv, pole) in enumerate(self.converters.units)
                     if conv == name and c.blocked[u]]
            status[name] = ("out" if not c.enabled[k] else "running" if not poles
                            else "blocked" if len(poles) == len(POLES)
                            else f"blocked {poles[0]}")
        return status

    def power_balance(self) -> PowerBalance:
        net = self._system.network
        n = net.n_nodes
        v, i = self._z[:n], self._z[n: self._n]
        port_power = v[self._ports] * self._control.current
        sources = {name: float(port_power[self.converters.conv == k].sum())
                   for k, name in enumerate(self.converters.names)}
        index = {label: k for k, label in enumerate(net.node_labels)}
        loads = {}
        for load in self.grid.loads:
            half = self.grid.bus(load.bus).nominal_v / 2.0
            loads[load.name] = sum(float(v[index[f"{load.bus}{p}"]]) ** 2 for p in POLES) \
                * load.power_w / 2.0 / half**2
        shunt = float(v @ net.conductance @ v) - sum(loads.values())
        return PowerBalance(sources, loads, float(net.resistance @ i**2), shunt)

    def branch_currents(self) -> dict[tuple[str, str, str], float]:
        """Per conducting segment (line, pole, segment), current from its `from` side."""
        net = self._system.network
        return dict(zip(net.branch_labels, self._z[net.n_nodes: self._n].tolist(),
                        strict=True))

    # --- internals --------------------------------------------------------------------

    def _enabled(self) -> NDArray[np.bool_]:
        return np.array([n not in self._switching.sources_out for n in self.converters.names])

    def _discrete(self, switching: Switching) -> _Discrete:
        cached = self._cache.get(switching)
        if cached is not None:
            return cached
        net = build_network(self.grid, self.converters, switching)
        ad, bd = zoh(*net.state_space(), self.dt)
        outputs = np.zeros((net.relay_taps.shape[0], ad.shape[0]))
        outputs[:, net.n_nodes:] = net.relay_taps
        step = np.vstack([np.hstack([ad, bd]), outputs @ np.hstack([ad, bd])])
        terminal = slice(0, self._n_terminal_nodes)
        arrester = self.grid.model.surge_clamp_pu * net.nominal_v[terminal]
        dc_link = net.freewheel[terminal]
        low = np.where(dc_link, np.minimum(arrester, 0.0), -np.inf)
        high = np.where(dc_link, np.maximum(arrester, 0.0), np.inf)
        if len(self._cache) >= _CACHE_SIZE:
            self._cache.pop(next(iter(self._cache)))
        self._cache[switching] = system = _Discrete(net, step, outputs, low, high)
        return system

    def _load_state(self, x: FloatArray) -> None:
        self._n = len(x)
        self._z = np.concatenate([x, self._control.current])

    def _switch(self, switching: Switching) -> None:
        if switching == self._switching:
            return
        old = self._system.network
        new_system = self._discrete(switching)
        x = self._z[: self._n]
        if new_system.network.node_labels != old.node_labels or \
                new_system.network.branch_labels != old.branch_labels:
            x = _carry_state(old, x, new_system.network, switching.fault, self.grid,
                             fault_moved=switching.fault != self._switching.fault)
        self._switching, self._system = switching, new_system
        self.converters.set_enabled(self._control, self._enabled())
        self._load_state(x)

    @staticmethod
    def _check(names: Iterable[str], known: tuple[str, ...], what: str) -> None:
        for name in names:
            if name not in known:
                raise GridModelError(f"unknown {what} {name!r}")


def _clamp_dc_links(poles: FloatArray, system: _Discrete) -> None:
    """Hold the DC-link pole voltages between zero (diodes) and the arrester level."""
    np.maximum(poles, system.clamp_low, out=poles)
    np.minimum(poles, system.clamp_high, out=poles)


class FaultBatch:
    """What-if faults stepped in lockstep; see `GridModel.what_if`.

    All members share the model's outages and breakers, so their networks have the same
    size; each keeps its own discretised network and watches one relay.
    """

    def __init__(self, model: GridModel, faults: Sequence[Fault], relays: Sequence[str]) -> None:
        if len(faults) != len(relays) or not faults:
            raise GridModelError("a what-if batch needs one relay per fault, and a fault")
        model._check(relays, model.relay_names, "relay")
        old = model._system.network
        x = model._z[: model._n]
        systems = [model._discrete(replace(model._switching, fault=f)) for f in faults]
        sizes = {s.network.n_nodes + len(s.network.branch_labels) for s in systems}
        if len(sizes) != 1:
            raise GridModelError("what-if faults must all lie on lines that conduct at "
                                 "both ends")
        n = sizes.pop()
        rows = []
        states = []
        for fault, relay, system in zip(faults, relays, systems, strict=True):
            k = 2 * model.relay_names.index(relay)
            rows.append(np.vstack([system.step[:n], system.step[n + k: n + k + 2]]))
            states.append(_carry_state(old, x, system.network, fault, model.grid,
                                       fault_moved=fault != model.fault))
        self._model = model
        self._n = n
        self._matrices = np.stack(rows)
        self._control = model._control.repeat(len(faults))
        self._z = np.hstack([np.stack(states), self._control.current])
        self._system = systems[0]  # the DC-link limits are the same for every member
        self._step = model._step      # the control law keeps the model's schedule

    def step(self) -> FloatArray:
        """Advance every member by dt; (members, 2) forward currents of their relays."""
        model, z, n = self._model, self._z, self._n
        if self._step % model.control_steps == 0:
            z[:, n:] = model.converters.step(self._control, z[:, model._ports])
        self._step += 1
        w = np.matmul(self._matrices, z[:, :, None])[:, :, 0]
        z[:, :n] = w[:, :n]
        _clamp_dc_links(z[:, : model._n_terminal_nodes], self._system)
        return w[:, n:]


def _carry_state(old: Network, x: FloatArray, new: Network, fault: Fault | None,
                 grid: Grid, fault_moved: bool) -> FloatArray:
    """Map the state onto a new network by label.

    A new fault point starts at the voltage interpolated along its line; a split segment
    carries the current of the whole line, a rejoined line that of its first segment;
    a segment that starts to conduct starts from zero.
    """
    volts = dict(zip(old.node_labels, x[: old.n_nodes], strict=True))
    amps = dict(zip(old.branch_labels, x[old.n_nodes:], strict=True))
    out = np.zeros(new.n_nodes + len(new.branch_labels))
    for k, label in enumerate(new.node_labels):
        is_fault_point = label.startswith(FAULT_TERMINAL)
        if label in volts and not (is_fault_point and fault_moved):
            out[k] = volts[label]
        elif fault is not None and is_fault_point:
            line, pole = grid.line(fault.line), label[len(FAULT_TERMINAL):]
            va = volts[f"{grid.line_terminal(line, line.from_bus)}{pole}"]
            vb = volts[f"{grid.line_terminal(line, line.to_bus)}{pole}"]
            out[k] = va + fault.position_pct / 100.0 * (vb - va)
    for k, (line_name, pole, seg) in enumerate(new.branch_labels, start=new.n_nodes):
        if seg == WHOLE:
            candidates = [(line_name, pole, s) for s in (WHOLE, FROM_SIDE, TO_SIDE)]
        else:
            candidates = [(line_name, pole, seg), (line_name, pole, WHOLE)]
        out[k] = next((amps[c] for c in candidates if c in amps), 0.0)
    return out
