from __future__ import annotations

import numpy as np
import pytest

from ied.grid.converters import RESTART_CHECK_STEPS, Converters, converter_ports
from ied.grid.topology import Grid


def _converters(grid: Grid) -> Converters:
    return Converters(grid, 1.0 / grid.model.steps_per_second)


def _running(conv: Converters, currents: np.ndarray | None = None):  # type: ignore[no-untyped-def]
    enabled = np.ones(len(conv.names), dtype=bool)
    return conv.initial_state(np.zeros(len(conv.ports)) if currents is None else currents,
                              enabled)


def test_two_ports_per_source_four_for_the_dcdc_stage(grid: Grid) -> None:
    ports = converter_ports(grid)
    by_converter: dict[str, int] = {}
    for p in ports:
        by_converter[p.converter] = by_converter.get(p.converter, 0) + 1
    assert by_converter == {"S1": 2, "S2": 2, "S3": 2, "S6": 2, "S8": 2, "DC7": 4}


def test_ratings_set_power_and_current_limits(grid: Grid) -> None:
    ports = {(p.converter, p.terminal, p.pole): p for p in converter_ports(grid)}
    s2 = ports[("S2", "B2", "+")]
    assert s2.power_w == pytest.approx(300e3 / 2)          # each pole half carries half
    assert s2.i_limit == pytest.approx(1.2 * 300e3 / 1500)  # Table I rating, 1.2 pu
    s1 = ports[("S1", "B1", "-")]
    assert s1.control == "voltage"
    assert s1.v_nom == -750.0
    assert s1.i_limit == pytest.approx(2.0 * 1e6 / 1500)
    low = ports[("DC7", "B7", "+")]
    high = ports[("DC7", "B7.hv", "+")]
    assert (low.control, high.control) == ("voltage", "power")
    assert low.v_nom == 190.0
    assert high.v_nom == 750.0


def test_power_port_current_is_power_over_voltage(grid: Grid) -> None:
    conv = _converters(grid)
    v = conv.v_nom * 0.95
    i = conv.power_current(v, np.zeros(len(conv.ports)))
    k = next(n for n, p in enumerate(conv.ports) if p.converter == "S6" and p.pole == "-")
    assert i[k] * v[k] == pytest.approx(conv.ports[k].power_w)


def test_power_port_current_is_limited_at_low_voltage(grid: Grid) -> None:
    conv = _converters(grid)
    i = conv.power_current(conv.v_nom * 0.3, np.zeros(len(conv.ports)))
    k = next(n for n, p in enumerate(conv.ports) if p.converter == "S3" and p.pole == "+")
    assert i[k] == pytest.approx(conv.i_limit[k])


def test_power_is_curtailed_across_the_overvoltage_band(grid: Grid) -> None:
    conv = _converters(grid)
    k = next(n for n, p in enumerate(conv.ports) if p.converter == "S8" and p.pole == "+")
    lo, hi = conv.ports[k].params.ov_curtail_pu or (0.0, 0.0)
    zeros = np.zeros(len(conv.ports))
    middle = conv.power_current(conv.v_nom * (lo + hi) / 2, zeros)[k]
    full = conv.power_current(conv.v_nom * lo, zeros)[k]
    assert middle * conv.v_nom[k] * (lo + hi) / 2 == pytest.approx(conv.ports[k].power_w / 2)
    assert full * conv.v_nom[k] * lo == pytest.approx(conv.ports[k].power_w)
    assert conv.power_current(conv.v_nom * (hi + 0.01), zeros)[k] == 0.0


def test_voltage_loop_pushes_current_up_to_its_limit_without_windup(grid: Grid) -> None:
    conv = _converters(grid)
    state = _running(conv)
    k = next(n for n, p in enumerate(conv.ports) if p.converter == "S1" and p.pole == "+")
    sag = conv.v_nom * 0.9
    steps = 20000
    for _ in range(steps):
        i = conv.step(state, sag)
    assert i[k] == pytest.approx(conv.i_limit[k])
    unlimited = conv.ki_dt[k] * (conv.v_nom[k] - sag[k]) * steps
    assert unlimited > 10 * conv.i_limit[k]
    assert state.integral[k] <= conv.i_limit[k]
    # Back at nominal the output leaves the limit at once: the integrator did not wind up.
    i = conv.step(state, conv.v_nom.copy())
    assert i[k] < conv.i_limit[k] - 0.5 * conv.kp[k] * (conv.v_nom[k] - sag[k])


def test_undervoltage_blocks_a_pv_converter_but_not_the_grid_vsc(grid: Grid) -> None:
    conv = _converters(grid)
    state = _running(conv)
    v = conv.v_nom.copy()
    v[[n for n, p in enumerate(conv.ports) if p.terminal in ("B1", "B2") and p.pole == "+"]] *= 0.3
    i = conv.step(state, v)
    s1 = [n for n, p in enumerate(conv.ports) if p.converter == "S1"]
    s2 = [n for n, p in enumerate(conv.ports) if p.converter == "S2"]
    assert state.blocked[conv.units.index(("S2", "+"))]
    assert not state.blocked[conv.units.index(("S2", "-"))]  # the healthy pole runs on
    assert not state.blocked[conv.units.index(("S1", "+"))]
    assert i[s2[0]] == 0.0
    assert i[s2[1]] != 0.0
    assert i[s1[0]] != 0.0


def test_blocked_converter_restarts_after_its_restart_time(grid: Grid) -> None:
    conv = _converters(grid)
    state = _running(conv)
    unit = conv.units.index(("S2", "+"))
    ports = conv.unit == unit
    low = conv.v_nom.copy()
    low[ports] *= 0.2
    conv.step(state, low)
    assert state.blocked[unit]
    restart_steps = conv.restart_s[unit] / conv.dt
    steps = 0
    while state.blocked[unit]:
        conv.step(state, conv.v_nom.copy())
        steps += 1
        assert steps < restart_steps + 2 * RESTART_CHECK_STEPS
    assert steps >= restart_steps - RESTART_CHECK_STEPS
    # Soft start: the current limit ramps up from zero, then the MPP power is reached.
    first = conv.step(state, conv.v_nom.copy())[ports][0]
    assert 0.0 < first < 0.1 * conv.i_power[ports][0]
    for _ in range(round(conv.ramp_total_s[unit] / conv.dt) + 2 * RESTART_CHECK_STEPS):
        full = conv.step(state, conv.v_nom.copy())[ports][0]
    assert full == pytest.approx(conv.i_power[ports][0])


def test_dcdc_high_side_carries_the_low_side_power(grid: Grid) -> None:
    conv = _converters(grid)
    low = [n for n, p in enumerate(conv.ports) if p.converter == "DC7" and p.control == "voltage"]
    high = [n for n, p in enumerate(conv.ports) if p.converter == "DC7" and p.control == "power"]
    current = np.zeros(len(conv.ports))
    current[low] = [-400.0, 400.0]     # the low side takes in 2 x 76 kW
    v = conv.v_nom.copy()
    i = conv.power_current(v, current)
    assert v[high] @ i[high] == pytest.approx(-(v[low] @ current[low]))
