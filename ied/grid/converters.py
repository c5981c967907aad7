"""The converters: current injections at their DC links, with their self-protection.

Each converter feeds both poles of its bipolar DC link, so it has one port per pole half
(pole to earthed midpoint). A port is a current source that its digital controller sets
once per step from the sampled DC-link voltage:

- "voltage" control (S1, the DC/DC stage's low side): a PI loop holds the pole voltage,
  tuned on the port's own DC-link capacitance; its output is current-limited, and the
  integrator tracks the limit (back-calculation), so it leaves the limit without windup.
- "power" control (PV at MPP, the generator at dispatch): i = P / v, current-limited, and
  curtailed linearly across `ov_curtail_pu` so an islanded source cannot drive its bus up.
- The DC/DC stage's high side carries the power its low side took in the previous step
  (lossless), as a "power" port whose set-point mirrors the low side.
- Blocking, per pole: a bipolar converter is one unit per pole (the DC/DC stage's unit
  spans both its sides). A unit whose DC voltage falls below `uv_block_pu` on any of its
  ports stops switching (zero current; its DC-link capacitor stays on the bus), so a
  pole-ground fault leaves the healthy pole running. It restarts once its ports have been
  above `uv_restore_pu` for `restart_ms`; its current limit then ramps up from zero over
  `restart_ramp_ms` (soft start). A converter with no `uv_block_pu` (the grid VSC) rides
  through in current limit.

The state arrays may carry a leading batch dimension: several what-if runs step together.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np
from numpy.typing import NDArray

from ied.grid.topology import HIGH_SIDE, POLES, ConverterParams, Grid

_NEVER = 1e30  # a threshold no per-unit voltage reaches
RESTART_CHECK_STEPS = 24  # how often blocked converters look at their voltages again
_VMIN_PU = 0.1  # below this per-unit voltage a power port's current stops rising

FloatArray = NDArray[np.float64]


@dataclass(frozen=True, slots=True)
class Port:
    converter: str
    terminal: str
    pole: str
    v_nom: float          # signed pole-to-midpoint voltage
    dc_link_f: float      # this half's DC-link capacitance
    i_limit: float
    control: str
    kp: float
    ki: float
    power_w: float        # set-point of a power port (per half)
    mirrors: int | None   # index of the low-side port a DC/DC high-side port follows
    params: ConverterParams


def converter_ports(grid: Grid) -> tuple[Port, ...]:
    """Two ports per source (by `kind` parameters), four per DC/DC stage, in file order."""
    ports: list[Port] = []
    for src in grid.sources:
        params = grid.model.converters[src.kind]
        ports += _ports(src.name, src.bus, grid.bus(src.bus).nominal_v, src.rating_w,
                        src.current_limit_pu, params, params.control)
    params = grid.model.converters["dcdc"]
    for stage in grid.dcdc_stages:
        low = _ports(stage.name, stage.bus, stage.low_side_v, stage.rating_w,
                     stage.current_limit_pu, params, "voltage")
        first = len(ports)
        ports += low
        high = _ports(stage.name, f"{stage.bus}.{HIGH_SIDE}", stage.high_side_v,
                      stage.rating_w, stage.current_limit_pu, params, "power")
        ports += [_mirror(p, first + k) for k, p in enumerate(high)]
    return tuple(ports)


def _ports(name: str, terminal: str, v_pole_pole: float, rating_w: float, limit_pu: float,
           params: ConverterParams, control: str) -> list[Port]:
    half = v_pole_pole / 2.0
    c_half = rating_w * params.dc_link_energy_ms * 1e-3 / half**2
    omega = 2.0 * np.pi * params.bandwidth_hz
    voltage = control == "voltage"
    return [Port(name, terminal, pole, half if pole == "+" else -half, c_half,
                 limit_pu * rating_w / v_pole_pole, control,
                 2.0 * params.damping * omega * c_half if voltage else 0.0,
                 omega**2 * c_half if voltage else 0.0,
                 0.0 if voltage else params.power_pu * rating_w / 2.0, None, params)
            for pole in POLES]


def _mirror(port: Port, low_side: int) -> Port:
    return Port(port.converter, port.terminal, port.pole, port.v_nom, port.dc_link_f,
                port.i_limit, port.control, 0.0, 0.0, 0.0, low_side, port.params)


@dataclass(slots=True)
class ControlState:
    """What the controllers remember between steps."""

    integral: FloatArray         # (ports) PI integrator, amperes
    current: FloatArray          # (ports) the current applied during the last step
    enabled: NDArray[np.bool_]   # (converters) in service
    blocked: NDArray[np.bool_]   # (units) a unit is one pole of one converter
    healthy_s: FloatArray        # (units) time all its ports have been above restore
    running: FloatArray          # (ports) 1.0 where the port's converter switches
    voltage_running: FloatArray  # running, on voltage-controlled ports only
    uv_armed: FloatArray         # uv_block on running ports; -inf elsewhere
    i_limit: FloatArray          # (ports) current limit, ramped after a restart
    neg_i_limit: FloatArray
    ramp_s: FloatArray           # (units) time since restart
    any_blocked: bool = False
    ramping: bool = False
    countdown: int = 0           # steps to the next restart check

    def repeat(self, batch: int) -> ControlState:
        """`batch` copies side by side, along a new leading axis."""
        return replace(self, **{f.name: np.repeat(getattr(self, f.name)[None], batch, axis=0)
                                for f in fields(self)
                                if isinstance(getattr(self, f.name), np.ndarray)})

    def copy(self) -> ControlState:
        return replace(self, **{f.name: getattr(self, f.name).copy() for f in fields(self)
                                if isinstance(getattr(self, f.name), np.ndarray)})


class Converters:
    """Per-port parameter arrays and the per-step control law.

    Voltages are handled per unit of each port's signed nominal voltage (r = v / v_nom,
    about +1 on both poles), so one expression serves both poles.
    """

    def __init__(self, grid: Grid, dt: float) -> None:
        self.ports = converter_ports(grid)
        self.names = tuple(dict.fromkeys(p.converter for p in self.ports))
        self.dt = dt
        ports = self.ports
        self.node = np.array([grid.node_index(p.terminal, p.pole) for p in ports])
        self.conv = np.array([self.names.index(p.converter) for p in ports])
        self.units = tuple(dict.fromkeys((p.converter, p.pole) for p in ports))
        self.unit = np.array([self.units.index((p.converter, p.pole)) for p in ports])
        self.membership = np.zeros((len(ports), len(self.units)))
        self.membership[np.arange(len(ports)), self.unit] = 1.0
        self.ports_per_unit = self.membership.sum(axis=0)
        self.v_nom = np.array([p.v_nom for p in ports])
        self.inv_v_nom = 1.0 / self.v_nom
        self.is_voltage = np.array([float(p.control == "voltage") for p in ports])
        self.v_ref = self.is_voltage * self.v_nom
        self.kp = np.array([p.kp for p in ports])
        self.ki_dt = np.array([p.ki for p in ports]) * dt
        self.i_limit = np.array([p.i_limit for p in ports])
        self.neg_i_limit = -self.i_limit
        self.power_w = np.array([p.power_w for p in ports])
        self.i_power = self.power_w * self.inv_v_nom  # P / v_nom: the current at nominal
        # High side of a DC/DC stage: i_power = -(v i)_low / v_nom_high.
        self.mirror = np.zeros((len(ports), len(ports)))
        for k, p in enumerate(ports):
            if p.mirrors is not None:
                self.mirror[p.mirrors, k] = -self.inv_v_nom[k]
        self.has_mirror = bool(self.mirror.any())
        band = [p.params.ov_curtail_pu if p.control == "power" and p.params.ov_curtail_pu
                else (_NEVER, 2 * _NEVER) for p in ports]
        inv_band = np.array([1.0 / (hi - lo) for lo, hi in band])
        self.curtail_slope = inv_band                       # share = c0 - slope * r
        self.curtail_c0 = np.array([hi for _, hi in band]) * inv_band
        self.uv_block = np.array([-_NEVER if p.params.uv_block_pu is None
                                  else p.params.uv_block_pu for p in ports])
        self.uv_restore = np.array([p.params.uv_restore_pu for p in ports])
        params = {p.converter: p.params for p in ports}
        self.restart_s = np.array([params[c].restart_ms * 1e-3 for c, _ in self.units])
        self.ramp_total_s = np.array([params[c].restart_ramp_ms * 1e-3 for c, _ in self.units])

    def initial_state(self, currents: FloatArray, enabled: NDArray[np.bool_]) -> ControlState:
        """Controllers in equilibrium delivering `currents` (a steady operating point)."""
        units = len(self.units)
        state = ControlState(self.is_voltage * currents, currents.copy(), enabled.copy(),
                             np.zeros(units, dtype=bool), np.zeros(units),
                             np.zeros(currents.shape), np.zeros(currents.shape),
                             np.zeros(currents.shape), self.i_limit.copy(),
                             self.neg_i_limit.copy(), np.full(units, np.inf))
        self._refresh_running(state)
        state.current *= state.running
        return state

    def set_enabled(self, state: ControlState, enabled: NDArray[np.bool_]) -> None:
        state.enabled = enabled.copy()
        self._refresh_running(state)

    def power_current(self, v: FloatArray, current: FloatArray,
                      share_floor: float = 0.0) -> FloatArray:
        """Currents of the power ports at voltages v (`current`: the ports' last currents,
        which set the DC/DC high sides); curtailed on overvoltage and limited.

        `share_floor` below 0 continues the curtailment ramp past zero power; only for a
        Newton slope that does not vanish beyond the ramp.
        """
        r = v * self.inv_v_nom
        i = self._power_term(v, r, current, share_floor)
        return np.minimum(np.maximum(i, self.neg_i_limit), self.i_limit)

    def _power_term(self, v: FloatArray, r: FloatArray, current: FloatArray,
                    share_floor: float = 0.0) -> FloatArray:
        i_power = self.i_power
        if self.has_mirror:
            i_power = i_power + (v * current).dot(self.mirror)
        share = np.minimum(np.maximum(self.curtail_c0 - self.curtail_slope * r, share_floor),
                           1.0)
        return i_power * share / np.maximum(r, _VMIN_PU)

    def step(self, state: ControlState, v: FloatArray) -> FloatArray:
        """Port currents for the coming step, from the pole voltages `v` at the ports."""
        r = v * self.inv_v_nom
        low = r < state.uv_armed
        if np.count_nonzero(low):
            self._block(state, low)
        if state.any_blocked or state.ramping:
            self._supervise(state, r)
        error = self.v_ref - v
        state.integral += self.ki_dt * error
        kp_error = self.kp * error
        raw = kp_error + state.integral + self._power_term(v, r, state.current)
        i = np.minimum(np.maximum(raw, state.neg_i_limit), state.i_limit)
        i *= state.running
        state.integral = (i - kp_error) * state.voltage_running  # tracks the limit
        state.current = i
        return i

    def _block(self, state: ControlState, low: NDArray[np.bool_]) -> None:
        new = low.dot(self.membership) > 0
        state.blocked |= new
        state.healthy_s[new] = 0.0
        self._refresh_running(state)

    def _supervise(self, state: ControlState, r: FloatArray) -> None:
        """Restart converters whose ports have all been above restore for restart_ms, and
        ramp the current limits of restarted ones up.

        Runs once per RESTART_CHECK_STEPS steps; blocking itself acts at every step.
        """
        state.countdown -= 1
        if state.countdown > 0:
            return
        state.countdown = RESTART_CHECK_STEPS
        period = RESTART_CHECK_STEPS * self.dt
        healthy = (r >= self.uv_restore).dot(self.membership) >= self.ports_per_unit
        state.healthy_s = np.where(state.blocked & healthy, state.healthy_s + period, 0.0)
        restart = state.healthy_s >= self.restart_s - 1e-12
        if restart.any():
            state.blocked &= ~restart
            state.healthy_s[restart] = 0.0
            state.ramp_s[restart] = 0.0
            self._refresh_running(state)
        state.ramp_s += period
        scale = np.minimum(state.ramp_s / np.maximum(self.ramp_total_s, 1e-12), 1.0)
        state.i_limit = self.i_limit * scale[..., self.unit]
        state.neg_i_limit = -state.i_limit
        state.ramping = bool((scale < 1.0).any())

    def _refresh_running(self, state: ControlState) -> None:
        state.running = (state.enabled[..., self.conv]
                         & ~state.blocked[..., self.unit]).astype(float)
        state.voltage_running = state.running * self.is_voltage
        state.uv_armed = np.where(state.running > 0, self.uv_block, -_NEVER)
        state.any_blocked = bool(state.blocked.any())
