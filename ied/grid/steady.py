"""The DC operating point a grid model starts from, so a run begins without transient.

In steady state the lines are resistances and the capacitors carry no current. The nodes
held by voltage-controlled ports sit at their references; the rest follow from Newton's
method (steps limited) on the nodal equations with the power ports' P / v currents. The
DC/DC stage's high side takes the power of its low side, found by an outer fixed point.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ied.errors import UsageError
from ied.grid.circuit import Network
from ied.grid.converters import Converters

_TOL_V = 1e-9
_MAX_ITER = 200
_MAX_STEP_PU = 0.05  # Newton steps are limited: the curtailment knee stops plain Newton


class OperatingPointError(UsageError, RuntimeError):
    """No steady state exists within the converters' limits. Bad configuration (exit 2):
    the grid as described, with its outages, cannot be at rest."""


def operating_point(network: Network, converters: Converters, enabled: NDArray[np.bool_],
                    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The state x = [node voltages, branch currents] and the port currents at rest."""
    g = network.dc_conductance()
    inj = network.injection
    running = enabled[converters.conv]
    held = running & (converters.is_voltage > 0)
    power_ports = (running & ~held).astype(float)
    v = network.nominal_v.copy()
    v[converters.node[held]] = converters.v_ref[held]
    free = np.ones(network.n_nodes, dtype=bool)
    free[converters.node[held]] = False
    currents = np.zeros(len(converters.ports))
    max_step = _MAX_STEP_PU * np.maximum(np.abs(network.nominal_v[free]), 1.0)
    for _ in range(_MAX_ITER):
        v_port = v[converters.node]
        i_power = converters.power_current(v_port, currents) * power_ports
        step = 1e-6 * np.abs(converters.v_nom)
        slope = (converters.power_current(v_port + step, currents, -np.inf)
                 - converters.power_current(v_port, currents, -np.inf)) * power_ports / step
        residual = g @ v - inj @ i_power
        jac = g[np.ix_(free, free)] - (inj[free] * slope) @ inj[free].T
        dv = np.clip(np.linalg.solve(jac, -residual[free]), -max_step, max_step)
        v[free] += dv
        new = np.where(held, (g @ v - inj @ i_power)[converters.node], i_power)
        settled = np.abs(dv).max(initial=0.0) < _TOL_V * np.abs(v).max()
        settled &= np.allclose(new, currents, rtol=1e-10, atol=1e-9)
        currents = new
        if settled:
            break
    else:
        raise OperatingPointError("the DC operating point did not converge")
    over = np.abs(currents) > converters.i_limit * (1 + 1e-9)
    if over.any():
        names = sorted({converters.ports[k].converter for k in np.flatnonzero(over)})
        raise OperatingPointError(f"no operating point within the current limit of "
                                  f"{', '.join(names)}")
    branch = -(network.incidence().T @ v) / network.resistance
    return np.concatenate([v, branch]), currents
