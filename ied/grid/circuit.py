"""The linear network of one switching state (breakers, source outages, fault).

Both poles are modelled: every terminal has a + and a - node whose voltages are taken to
the earthed midpoint (TN-S: the converters' DC-link midpoints and PE are one reference;
the PE impedance is taken as part of the fault resistance). Each line is two conductors,
each a series R-L branch. Loads are constant resistances, one per pole half, that draw
their rating at nominal voltage. Every node has its stray capacitance and insulation
leakage to ground, so each node voltage is a state and the DC operating point is unique.

A fault splits its line at the fault point (nodes F+ and F-). A line segment conducts only
while the breaker at its bus end is closed: an opened breaker forces its current to zero
(ideal DC breaker; see docs/grid.md).

Every node with a DC link (a converter or a load) is marked: its converter's diodes keep
that pole's voltage from reversing (the model clamps it; see model.py).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from ied.grid.converters import Converters
from ied.grid.faults import Fault, FaultError, FaultKind
from ied.grid.topology import POLES, Grid, relay_name

FAULT_TERMINAL = "F"
WHOLE, FROM_SIDE, TO_SIDE = "ab", "a", "b"  # a line segment: all of it, or one side of a fault


@dataclass(frozen=True, slots=True)
class Switching:
    """What selects a network: open breakers (by relay name), sources out, the fault."""

    open_breakers: frozenset[str] = field(default_factory=frozenset)
    sources_out: frozenset[str] = field(default_factory=frozenset)
    fault: Fault | None = None


@dataclass(frozen=True, slots=True)
class Network:
    node_labels: tuple[str, ...]                       # "B1+", "B1-", ..., "F+", "F-"
    branch_labels: tuple[tuple[str, str, str], ...]    # (line, pole, segment)
    branch_nodes: NDArray[np.intp]                     # (branches, 2): from node, to node
    resistance: NDArray[np.float64]
    inductance: NDArray[np.float64]
    nominal_v: NDArray[np.float64]     # signed pole-to-midpoint voltage (0 at a fault point)
    capacitance: NDArray[np.float64]
    conductance: NDArray[np.float64]   # resistive shunts and couplings: G v = current out
    injection: NDArray[np.float64]     # (nodes, ports): 1 where an in-service port feeds
    freewheel: NDArray[np.bool_]       # nodes with a DC link, so with freewheeling diodes
    relay_taps: NDArray[np.float64]    # (relays * 2 poles, branches): forward-current map

    @property
    def n_nodes(self) -> int:
        return len(self.node_labels)

    def incidence(self) -> NDArray[np.float64]:
        """(nodes, branches): -1 where a branch leaves a node, +1 where it enters."""
        inc = np.zeros((self.n_nodes, len(self.branch_labels)))
        cols = np.arange(len(self.branch_labels))
        inc[self.branch_nodes[:, 0], cols] = -1.0
        inc[self.branch_nodes[:, 1], cols] = 1.0
        return inc

    def state_space(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """x' = A x + B u with x = [node voltages, branch currents], u = port currents."""
        inc = self.incidence()
        n, nb = inc.shape
        inv_c = (1.0 / self.capacitance)[:, None]
        inv_l = (1.0 / self.inductance)[:, None]
        a = np.zeros((n + nb, n + nb))
        a[:n, :n] = -inv_c * self.conductance
        a[:n, n:] = inv_c * inc
        a[n:, :n] = -inv_l * inc.T
        a[n:, n:] = -np.diag(self.resistance / self.inductance)
        b = np.zeros((n + nb, self.injection.shape[1]))
        b[:n] = inv_c * self.injection
        return a, b

    def dc_conductance(self) -> NDArray[np.float64]:
        """Nodal conductance with every branch at its resistance (the steady state)."""
        inc = self.incidence()
        return self.conductance + (inc / self.resistance) @ inc.T


def build_network(grid: Grid, converters: Converters, switching: Switching) -> Network:
    fault = switching.fault
    if fault is not None and fault.line not in {line.name for line in grid.lines}:
        raise FaultError(f"fault on unknown line {fault.line!r}")
    labels = [f"{t}{p}" for t in grid.terminals for p in POLES]
    if fault is not None:
        labels += [f"{FAULT_TERMINAL}{p}" for p in POLES]
    index = {label: k for k, label in enumerate(labels)}
    n = len(labels)
    nominal = np.zeros(n)
    for t in grid.terminals:
        for pole in POLES:
            nominal[index[f"{t}{pole}"]] = grid.terminal_voltage(t) / (2.0 if pole == "+" else -2.0)
    model = grid.model
    cap = np.full(n, model.stray_capacitance_f)
    shunt = np.full(n, 1.0 / model.leakage_resistance_ohm)
    freewheel = np.zeros(n, dtype=bool)
    for load in grid.loads:
        half = grid.bus(load.bus).nominal_v / 2.0
        for pole in POLES:
            k = index[f"{load.bus}{pole}"]
            shunt[k] += load.power_w / 2.0 / half**2
            cap[k] += load.power_w * model.load_dc_link_energy_ms * 1e-3 / half**2
            freewheel[k] = True
    injection = np.zeros((n, len(converters.ports)))
    for k, port in enumerate(converters.ports):
        if port.converter not in switching.sources_out:
            cap[converters.node[k]] += port.dc_link_f
            injection[converters.node[k], k] = 1.0
            freewheel[converters.node[k]] = True
    conductance = np.diag(shunt)
    if fault is not None:
        _stamp_fault(conductance, index, fault, model.min_fault_resistance_ohm)

    branches: list[tuple[str, str, str]] = []
    ends: list[tuple[int, int]] = []
    lengths: list[float] = []
    for line in grid.lines:
        a_end = grid.line_terminal(line, line.from_bus)
        b_end = grid.line_terminal(line, line.to_bus)
        a_closed = relay_name(line.from_bus, line.to_bus) not in switching.open_breakers
        b_closed = relay_name(line.to_bus, line.from_bus) not in switching.open_breakers
        if fault is not None and fault.line == line.name:
            len_a, len_b = fault.segment_lengths(line.length_km, model.min_segment_km)
            segments = [(FROM_SIDE, a_end, FAULT_TERMINAL, len_a, a_closed),
                        (TO_SIDE, FAULT_TERMINAL, b_end, len_b, b_closed)]
        else:
            segments = [(WHOLE, a_end, b_end, line.length_km, a_closed and b_closed)]
        for pole in POLES:
            for seg, start, stop, length, closed in segments:
                if closed:
                    branches.append((line.name, pole, seg))
                    ends.append((index[f"{start}{pole}"], index[f"{stop}{pole}"]))
                    lengths.append(length)
    km = np.array(lengths)
    return Network(
        node_labels=tuple(labels),
        branch_labels=tuple(branches),
        branch_nodes=np.array(ends, dtype=np.intp).reshape(-1, 2),
        resistance=km * grid.resistance_ohm_per_km,
        inductance=km * grid.inductance_h_per_km,
        nominal_v=nominal,
        capacitance=cap,
        conductance=conductance,
        injection=injection,
        freewheel=freewheel,
        relay_taps=_relay_taps(grid, branches),
    )


def _stamp_fault(g: NDArray[np.float64], index: dict[str, int], fault: Fault,
                 min_ohm: float) -> None:
    conductance = 1.0 / max(fault.resistance_ohm, min_ohm)
    if fault.kind is FaultKind.POLE_GROUND:
        k = index[f"{FAULT_TERMINAL}{fault.pole}"]
        g[k, k] += conductance
        return
    p, m = index[f"{FAULT_TERMINAL}+"], index[f"{FAULT_TERMINAL}-"]
    g[p, p] += conductance
    g[m, m] += conductance
    g[p, m] -= conductance
    g[m, p] -= conductance


def _relay_taps(grid: Grid, branches: list[tuple[str, str, str]]) -> NDArray[np.float64]:
    """Row 2r + pole: the relay's forward current on that pole, from the branch currents.

    Branches are oriented from the line's `from` bus. Forward is out of the relay's bus on
    the + conductor and back into it on the - conductor, so both poles read positive for
    power (and fault current) flowing from the relay's bus into its line.
    """
    position = {label: k for k, label in enumerate(branches)}
    relays = grid.relays
    taps = np.zeros((2 * len(relays), len(branches)))
    for r, relay in enumerate(relays):
        own_side = FROM_SIDE if relay.at_from_end else TO_SIDE
        for p, pole in enumerate(POLES):
            sign = (1.0 if relay.at_from_end else -1.0) * (1.0 if pole == "+" else -1.0)
            for seg in (WHOLE, own_side):
                k = position.get((relay.line, pole, seg))
                if k is not None:
                    taps[2 * r + p, k] = sign
    return taps
