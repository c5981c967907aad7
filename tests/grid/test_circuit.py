from __future__ import annotations

import numpy as np
import pytest

from ied.grid.circuit import Network, Switching, build_network
from ied.grid.converters import Converters
from ied.grid.faults import Fault, FaultError, FaultKind
from ied.grid.topology import Grid

NORMAL = Switching()


def _network(grid: Grid, switching: Switching = NORMAL) -> Network:
    return build_network(grid, Converters(grid, 1.0 / grid.model.steps_per_second), switching)


def test_both_poles_of_every_terminal_and_line(grid: Grid) -> None:
    net = _network(grid)
    assert net.n_nodes == 2 * 15                       # 14 buses + the DC/DC high side
    assert len(net.branch_labels) == 2 * 20
    k = net.branch_labels.index(("L12", "+", "ab"))
    assert net.resistance[k] == pytest.approx(5 * 0.018)
    assert net.inductance[k] == pytest.approx(5 * 3.2e-3)


def test_loads_are_resistances_drawing_their_rating_at_nominal(grid: Grid) -> None:
    net = _network(grid)
    k = net.node_labels.index("B9+")
    leak = 1.0 / grid.model.leakage_resistance_ohm
    assert (net.conductance[k, k] - leak) * 750.0**2 * 2 == pytest.approx(130e3)


def test_a_fault_splits_its_line_in_two_segments(grid: Grid) -> None:
    net = _network(grid, Switching(fault=Fault(FaultKind.POLE_POLE, "L23", 40.0, 0.5)))
    a = net.branch_labels.index(("L23", "-", "a"))
    b = net.branch_labels.index(("L23", "-", "b"))
    assert net.inductance[a] + net.inductance[b] == pytest.approx(5 * 3.2e-3)
    assert net.resistance[a] == pytest.approx(2 * 0.018)
    f_pos, f_neg = net.node_labels.index("F+"), net.node_labels.index("F-")
    assert net.conductance[f_pos, f_neg] == pytest.approx(-2.0)  # 1 / 0.5 ohm pole to pole
    assert ("L23", "+", "ab") not in net.branch_labels


def test_pole_ground_fault_touches_one_conductor_only(grid: Grid) -> None:
    net = _network(grid, Switching(fault=Fault(FaultKind.POLE_GROUND, "L12", 50.0, 0.25, "-")))
    f_pos, f_neg = net.node_labels.index("F+"), net.node_labels.index("F-")
    leak = 1.0 / grid.model.leakage_resistance_ohm
    assert net.conductance[f_neg, f_neg] == pytest.approx(4.0 + leak)
    assert net.conductance[f_pos, f_pos] == pytest.approx(leak)
    assert net.conductance[f_pos, f_neg] == 0.0


def test_an_open_breaker_stops_its_segment(grid: Grid) -> None:
    net = _network(grid, Switching(open_breakers=frozenset({"R21"})))
    assert not any(label[0] == "L12" for label in net.branch_labels)
    faulted = _network(grid, Switching(open_breakers=frozenset({"R21"}),
                                       fault=Fault(FaultKind.POLE_POLE, "L12", 50.0)))
    assert {lab for lab in faulted.branch_labels if lab[0] == "L12"} == \
        {("L12", "+", "a"), ("L12", "-", "a")}


def test_relay_taps_read_forward_current_on_both_poles(grid: Grid) -> None:
    net = _network(grid)
    rows = {name: 2 * k for k, name in enumerate(r.name for r in grid.relays)}
    pos = net.branch_labels.index(("L12", "+", "ab"))
    neg = net.branch_labels.index(("L12", "-", "ab"))
    assert net.relay_taps[rows["R12"], pos] == 1.0      # + conductor, out of B1
    assert net.relay_taps[rows["R12"] + 1, neg] == -1.0  # - conductor, back into B1
    assert net.relay_taps[rows["R21"], pos] == -1.0
    assert net.relay_taps[rows["R21"] + 1, neg] == 1.0


def test_state_space_is_stable_with_and_without_a_fault(grid: Grid) -> None:
    for switching in (Switching(), Switching(fault=Fault(FaultKind.POLE_POLE, "L12", 50.0))):
        a, _ = _network(grid, switching).state_space()
        assert np.linalg.eigvals(a).real.max() < 0.0


def test_fault_on_an_unknown_line_is_refused(grid: Grid) -> None:
    with pytest.raises(FaultError, match="L99"):
        _network(grid, Switching(fault=Fault(FaultKind.POLE_POLE, "L99", 50.0)))
