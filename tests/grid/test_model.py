"""Physics of the grid model: steady state, faults, breakers, outages, stability."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ied.grid.faults import Fault, FaultKind
from ied.grid.model import GridModel, GridModelError, GridSample
from ied.grid.topology import Grid, load_grid


def _run(model: GridModel, seconds: float) -> list[GridSample]:
    return [model.step() for _ in range(round(seconds / model.dt))]


def _relay(model: GridModel, name: str) -> int:
    return model.relay_names.index(name)


def test_steady_state_power_balance(grid: Grid) -> None:
    model = GridModel(grid)
    _run(model, 0.2)
    balance = model.power_balance()
    produced = sum(balance.sources_w.values())
    consumed = sum(balance.loads_w.values()) + balance.line_losses_w + balance.shunt_losses_w
    assert balance.line_losses_w > 0.0
    assert produced == pytest.approx(consumed, rel=1e-6)
    assert abs(balance.mismatch_w) < 1e-6 * produced


def test_loads_draw_their_table_one_ratings(grid: Grid) -> None:
    model = GridModel(grid)
    balance = model.power_balance()
    for load in grid.loads:
        assert balance.loads_w[load.name] == pytest.approx(load.power_w, rel=0.03)


def test_start_is_a_steady_state(grid: Grid) -> None:
    model = GridModel(grid)
    before = model.sample()
    after = _run(model, 0.25)[-1]
    assert np.abs(after.bus_voltages - before.bus_voltages).max() < 1e-6
    assert np.abs(after.relay_currents - before.relay_currents).max() < 1e-6


def test_pole_currents_balance_in_normal_operation(grid: Grid) -> None:
    sample = GridModel(grid).sample()
    assert np.allclose(sample.relay_currents[:, 0], sample.relay_currents[:, 1], atol=1e-6)
    assert np.allclose(sample.bus_voltages[:, 0], -sample.bus_voltages[:, 1], atol=1e-6)


def test_fault_current_rises_within_two_milliseconds(grid: Grid) -> None:
    model = GridModel(grid)
    prefault = np.abs(model.sample().relay_current)
    model.apply_fault(Fault(FaultKind.POLE_POLE, "L12", 50.0))
    at_2ms = _run(model, 2e-3)[-1].relay_current
    for name in ("R12", "R21"):  # the pickup rule's floor: twice the line's load current
        k = _relay(model, name)
        assert at_2ms[k] > 2.0 * prefault[k]


def test_close_in_fault_peaks_within_a_few_milliseconds(grid: Grid) -> None:
    model = GridModel(grid)
    model.apply_fault(Fault(FaultKind.POLE_POLE, "L12", 2.0))
    current = np.array([s.relay_current[_relay(model, "R12")] for s in _run(model, 10e-3)])
    t_peak = (int(np.argmax(current)) + 1) * model.dt
    assert 0.5e-3 < t_peak < 4e-3             # the B1 DC link discharging into the fault
    assert current.max() > 10 * abs(GridModel(grid).sample().relay_current[0])


def test_both_breakers_open_end_the_line_current(grid: Grid) -> None:
    model = GridModel(grid)
    model.apply_fault(Fault(FaultKind.POLE_POLE, "L12", 50.0))
    _run(model, 10e-3)
    r12, r21 = _relay(model, "R12"), _relay(model, "R21")
    model.open_breaker("R12")
    fed = _run(model, 5e-3)
    assert np.abs(fed[-1].relay_currents[r12]).max() == 0.0
    assert fed[-1].relay_current[r21] > 100.0   # still fed from B2
    model.open_breaker("R21")
    after = _run(model, 50e-3)
    for s in after:
        assert np.abs(s.relay_currents[[r12, r21]]).max() == 0.0
    assert model.breakers["R12"] is False and model.breakers["R21"] is False
    assert model.breaker_closed("R23")


def test_cleared_fault_lets_the_grid_recover(grid: Grid) -> None:
    model = GridModel(grid)
    model.apply_fault(Fault(FaultKind.POLE_POLE, "L12", 50.0))
    _run(model, 24e-3)
    assert "blocked" in {s.split()[0] for s in model.converter_status().values()}
    model.open_breaker("R12")
    model.open_breaker("R21")
    end = _run(model, 0.6)[-1]
    assert set(model.converter_status().values()) == {"running"}
    pole = np.abs(end.bus_voltages) / np.array([[b.nominal_v / 2] * 2 for b in grid.buses])
    assert pole.min() > 0.95 and pole.max() < 1.1


def test_dc_links_do_not_reverse_polarity(grid: Grid) -> None:
    model = GridModel(grid)
    model.apply_fault(Fault(FaultKind.POLE_POLE, "L12", 50.0))
    voltages = np.array([s.bus_voltages for s in _run(model, 40e-3)])
    assert voltages[..., 0].min() >= 0.0
    assert voltages[..., 1].max() <= 0.0
    assert voltages[:, 0, 0].min() < 1.0        # B1 + did collapse to zero


def test_pole_ground_fault_differs_from_pole_pole(grid: Grid) -> None:
    r12 = 0
    results = {}
    for kind in FaultKind:
        model = GridModel(grid)
        prefault = model.sample().relay_currents[r12].copy()
        model.apply_fault(Fault(kind, "L12", 50.0, 0.0, "+"))
        run = _run(model, 10e-3)
        currents = np.array([s.relay_currents[r12] for s in run])
        results[kind] = (prefault, currents, run[-1].bus_voltages[1])  # B2
    prefault, currents, b2 = results[FaultKind.POLE_GROUND]
    assert currents[-1, 0] > 5 * abs(prefault[0])            # + conductor carries the fault
    assert np.abs(currents[:, 1] - prefault[1]).max() < 0.15 * abs(currents[-1, 0])
    assert b2[0] < 0.2 * 750 and b2[1] < -0.8 * 750          # - pole keeps its voltage
    prefault, currents, b2 = results[FaultKind.POLE_POLE]
    assert currents[-1, 1] == pytest.approx(currents[-1, 0], rel=1e-6)
    assert b2[0] < 0.2 * 750 and b2[1] > -0.2 * 750


def test_fault_resistance_limits_the_fault_current(grid: Grid) -> None:
    peaks = []
    for ohm in (0.0, 1.0, 5.0):
        model = GridModel(grid)
        model.apply_fault(Fault(FaultKind.POLE_POLE, "L12", 50.0, ohm))
        peaks.append(max(s.relay_current[0] for s in _run(model, 20e-3)))
    assert peaks[0] > peaks[1] > peaks[2]


def test_negative_pole_ground_fault_mirrors_the_positive(grid: Grid) -> None:
    runs = {}
    for pole in ("+", "-"):
        model = GridModel(grid)
        model.apply_fault(Fault(FaultKind.POLE_GROUND, "L23", 30.0, 0.1, pole))
        runs[pole] = _run(model, 5e-3)[-1].relay_currents[_relay(model, "R23")]
    assert runs["+"][0] == pytest.approx(runs["-"][1], rel=1e-3)
    assert runs["+"][1] == pytest.approx(runs["-"][0], rel=1e-3)


def test_scheduled_fault_starts_at_its_inception(grid: Grid) -> None:
    model = GridModel(grid)
    steady = model.sample().relay_current[0]
    model.schedule_fault(Fault(FaultKind.POLE_POLE, "L12", 50.0), 5e-3)
    run = _run(model, 10e-3)
    inception = next(k for k, s in enumerate(run) if abs(s.relay_current[0] - steady) > 1.0)
    assert inception * model.dt == pytest.approx(5e-3, abs=2 * model.dt)
    assert model.fault is not None and model.fault.line == "L12"


def test_a_moved_fault_starts_from_its_new_place(grid: Grid) -> None:
    model = GridModel(grid)
    model.apply_fault(Fault(FaultKind.POLE_GROUND, "L12", 50.0, 0.0))
    _run(model, 5e-3)
    model.apply_fault(Fault(FaultKind.POLE_GROUND, "L613", 50.0, 100.0))
    point = model.power_balance()  # the fault point sits on L613 between B6 and B13
    assert point.shunt_losses_w > 1e3  # 100 ohm across about 750 V: several kW at once
    after = _run(model, 1e-3)[-1]
    assert np.isfinite(after.relay_currents).all()


def test_line_outage_opens_its_breakers_and_removes_its_current(grid: Grid) -> None:
    model = GridModel(grid, line_outages=["L25"])
    sample = model.sample()
    for name in model.line_breakers("L25"):
        assert model.breakers[name] is False
        assert np.all(sample.relay_currents[_relay(model, name)] == 0.0)
    normal = GridModel(grid).sample()
    k = _relay(model, "R12")
    assert sample.relay_current[k] != pytest.approx(normal.relay_current[k], abs=0.1)


def test_source_outage_removes_the_converter(grid: Grid) -> None:
    model = GridModel(grid, source_outages=["S6"])
    assert model.converter_status()["S6"] == "out"
    assert model.sources_in_service["S6"] is False
    balance = model.power_balance()
    assert balance.sources_w["S6"] == 0.0
    normal = GridModel(grid).power_balance()
    assert balance.sources_w["S1"] > normal.sources_w["S1"] + 400e3   # the slack takes over


def test_grid_without_its_slack_settles_on_its_power_balance(grid: Grid) -> None:
    model = GridModel(grid, source_outages=["S1"])
    end = _run(model, 0.2)[-1]
    assert model.power_balance().sources_w["S1"] == 0.0
    assert abs(model.power_balance().mismatch_w) < 1.0
    pole = np.abs(end.bus_voltages[:, 0]) / np.array([b.nominal_v / 2 for b in grid.buses])
    assert pole.min() > 0.8 and pole.max() < 1.2


def test_disconnect_and_reconnect_a_source_at_run_time(grid: Grid) -> None:
    model = GridModel(grid)
    model.disconnect_source("S3")
    _run(model, 0.3)
    assert model.power_balance().sources_w["S3"] == 0.0
    model.connect_source("S3")
    _run(model, 0.3)
    assert model.power_balance().sources_w["S3"] == pytest.approx(400e3, rel=1e-3)


def test_long_run_stays_bounded(grid: Grid) -> None:
    model = GridModel(grid)
    model.schedule_fault(Fault(FaultKind.POLE_GROUND, "L910", 70.0, 0.5, "-"), 0.05)
    run = _run(model, 0.1)
    model.open_breaker("R910")
    model.open_breaker("R109")
    run += _run(model, 2.9)
    volts = np.array([s.bus_voltages for s in run])
    amps = np.array([s.relay_currents for s in run])
    assert np.isfinite(volts).all() and np.isfinite(amps).all()
    assert np.abs(volts).max() <= grid.model.surge_clamp_pu * 750 + 1e-6
    assert np.abs(amps[-2400:] - amps[-1]).max() < 1.0          # settled again
    assert model.time_s == pytest.approx(3.0)


def test_discrete_network_is_stable(grid: Grid) -> None:
    model = GridModel(grid)
    model.apply_fault(Fault(FaultKind.POLE_POLE, "L611", 20.0, 0.01))
    n = model._n  # the discrete map itself is what is being checked
    ad = model._system.step[:n, :n]
    assert np.abs(np.linalg.eigvals(ad)).max() < 1.0


def test_snapshot_restore_replays_the_same_run(grid: Grid) -> None:
    model = GridModel(grid)
    snap = model.snapshot()
    model.apply_fault(Fault(FaultKind.POLE_POLE, "L24", 60.0))
    first = [s.relay_currents for s in _run(model, 5e-3)]
    model.restore(snap)
    assert model.fault is None and model.time_s == 0.0
    model.apply_fault(Fault(FaultKind.POLE_POLE, "L24", 60.0))
    second = [s.relay_currents for s in _run(model, 5e-3)]
    assert np.array_equal(np.array(first), np.array(second))


def test_advance_is_steps_in_one_call(grid: Grid) -> None:
    """advance() takes the steps between control updates as one product: the same steps,
    up to rounding, except where a DC-link clamp acts mid-chunk (checked per chunk)."""
    stepped, advanced = GridModel(grid), GridModel(grid)
    for model in (stepped, advanced):
        model.schedule_fault(Fault(FaultKind.POLE_POLE, "L45", 30.0), 1e-3)
    for _ in range(8):
        last = [stepped.step() for _ in range(5)][-1]
        sample = advanced.advance(5)
        assert sample.time_s == pytest.approx(last.time_s)
        scale = max(1.0, float(np.abs(last.relay_currents).max()))
        assert np.abs(sample.relay_currents - last.relay_currents).max() < 1e-3 * scale
        assert np.abs(sample.bus_voltages - last.bus_voltages).max() < 1e-3 * max(
            1.0, float(np.abs(last.bus_voltages).max()))


def test_steps_per_sample_must_divide_evenly(grid: Grid) -> None:
    model = GridModel(grid)
    assert model.steps_per_sample(4800) * 4800 == grid.model.steps_per_second
    with pytest.raises(GridModelError, match="7000"):
        model.steps_per_sample(7000)


@pytest.mark.parametrize("call", [
    lambda m: m.open_breaker("R99"),
    lambda m: m.close_breaker("R1"),
    lambda m: m.disconnect_source("S4"),
    lambda m: m.line_breakers("L11"),
])
def test_unknown_names_are_refused(grid: Grid, call) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(GridModelError, match="unknown"):
        call(GridModel(grid))


def test_outage_of_an_unknown_line_is_refused(grid: Grid) -> None:
    with pytest.raises(GridModelError, match="L99"):
        GridModel(grid, line_outages=["L99"])


LINES = [line.name for line in load_grid().lines]


@settings(max_examples=25, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(line=st.sampled_from(LINES), kind=st.sampled_from(list(FaultKind)),
       pole=st.sampled_from(["+", "-"]), position=st.floats(0.0, 100.0),
       resistance=st.floats(0.0, 50.0))
def test_any_fault_keeps_the_dc_links_within_their_limits(
        grid: Grid, line: str, kind: FaultKind, pole: str, position: float,
        resistance: float) -> None:
    model = GridModel(grid)
    model.apply_fault(Fault(kind, line, position, resistance, pole))
    half = np.array([[b.nominal_v / 2] for b in grid.buses])
    for s in _run(model, 3e-3):
        assert np.isfinite(s.relay_currents).all()
        assert (s.bus_voltages[:, 0] >= 0).all() and (s.bus_voltages[:, 1] <= 0).all()
        assert (np.abs(s.bus_voltages) <= grid.model.surge_clamp_pu * half + 1e-9).all()
