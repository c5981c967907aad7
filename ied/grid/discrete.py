"""Exact (zero-order-hold) discretisation of a linear network, with numpy only.

x' = A x + B u with u held over a step gives x[k+1] = Ad x[k] + Bd u[k], Ad = e^(A dt),
Bd = integral of e^(A s) B over the step. This is exact for the linear network (lines,
capacitors, resistive loads, fault resistance), unconditionally stable, and, unlike the
trapezoidal rule, lets stiff modes (1 m line stubs, the stray capacitance of a fault point,
a chopped inductor current) decay instead of ringing at the Nyquist frequency. The
converter currents are the held input u: a digital controller samples once per step.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

# Higham (2005), "The scaling and squaring method for the matrix exponential revisited":
# degree-13 Pade coefficients and the 1-norm bound below which no scaling is needed.
_PADE13 = (64764752532480000.0, 32382376266240000.0, 7771770303897600.0,
           1187353796428800.0, 129060195264000.0, 10559470521600.0, 670442572800.0,
           33522128640.0, 1323241920.0, 40840800.0, 960960.0, 16380.0, 182.0, 1.0)
_THETA13 = 5.371920351148152


def expm(a: NDArray[np.float64]) -> NDArray[np.float64]:
    """Matrix exponential by scaling and squaring with a [13/13] Pade approximant."""
    norm = float(np.linalg.norm(a, 1))
    # within the bound no scaling; below it norm / theta can underflow (a subnormal
    # entry) and log2 would give -inf
    squarings = int(np.ceil(np.log2(norm / _THETA13))) if norm > _THETA13 else 0
    a = a / 2.0**squarings
    b = _PADE13
    ident = np.eye(a.shape[0])
    a2 = a @ a
    a4 = a2 @ a2
    a6 = a2 @ a4
    u = a @ (a6 @ (b[13] * a6 + b[11] * a4 + b[9] * a2)
             + b[7] * a6 + b[5] * a4 + b[3] * a2 + b[1] * ident)
    v = (a6 @ (b[12] * a6 + b[10] * a4 + b[8] * a2)
         + b[6] * a6 + b[4] * a4 + b[2] * a2 + b[0] * ident)
    r: NDArray[np.float64] = np.linalg.solve(v - u, v + u)
    for _ in range(squarings):
        r = r @ r
    return r


def zoh(a: NDArray[np.float64], b: NDArray[np.float64],
        dt: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """(Ad, Bd) for a step dt, from one exponential of the augmented matrix [[A, B], [0, 0]]."""
    n, m = b.shape
    aug = np.zeros((n + m, n + m))
    aug[:n, :n] = a * dt
    aug[:n, n:] = b * dt
    e = expm(aug)
    return np.ascontiguousarray(e[:n, :n]), np.ascontiguousarray(e[:n, n:])
