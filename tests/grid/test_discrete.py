from __future__ import annotations

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from ied.grid.discrete import expm, zoh


def test_expm_of_a_rotation_generator() -> None:
    w = 3.0
    r = expm(np.array([[0.0, w], [-w, 0.0]]))
    assert np.allclose(r, [[np.cos(w), np.sin(w)], [-np.sin(w), np.cos(w)]], atol=1e-13)


def test_expm_of_a_stiff_diagonal_needs_scaling() -> None:
    d = np.array([-1e5, -1.0, 2.0])
    assert np.allclose(expm(np.diag(d)), np.diag(np.exp(d)), rtol=1e-10, atol=1e-15)


def test_expm_of_a_nilpotent_matrix_is_its_finite_series() -> None:
    n = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]])
    assert np.allclose(expm(n), np.eye(3) + n + n @ n / 2.0, atol=1e-14)


SUBNORMAL = np.diag([5e-324, 0.0, 0.0, 0.0, 0.0])  # hypothesis found it: norm / theta -> 0


@settings(max_examples=60, deadline=None)
@given(arrays(np.float64, (5, 5), elements=st.floats(-3, 3)))
@example(SUBNORMAL)
def test_expm_inverse_is_expm_of_minus(a: np.ndarray) -> None:
    assert np.allclose(expm(a) @ expm(-a), np.eye(5), atol=1e-9)


@settings(max_examples=60, deadline=None)
@given(arrays(np.float64, (5, 5), elements=st.floats(-3, 3)))
@example(SUBNORMAL)
def test_expm_squares_like_the_exponential(a: np.ndarray) -> None:
    half = expm(a)
    assert np.allclose(expm(2 * a), half @ half, rtol=1e-9, atol=1e-9 * np.abs(half).max() ** 2)


@settings(max_examples=30, deadline=None)
@given(arrays(np.float64, (6, 6), elements=st.floats(-5, 5)))
def test_expm_matches_scipy(a: np.ndarray) -> None:
    linalg = pytest.importorskip("scipy.linalg")
    reference = linalg.expm(a)
    assert np.allclose(expm(a), reference, rtol=1e-9, atol=1e-9 * np.abs(reference).max())


def test_zoh_of_a_first_order_lag_is_exact() -> None:
    a, b, dt = 250.0, 4.0, 1e-3
    ad, bd = zoh(np.array([[-a]]), np.array([[b]]), dt)
    assert ad[0, 0] == pytest.approx(np.exp(-a * dt), rel=1e-13)
    assert bd[0, 0] == pytest.approx(b * (1 - np.exp(-a * dt)) / a, rel=1e-12)


def test_zoh_of_an_lc_tank_conserves_its_energy() -> None:
    ind, cap, dt = 16e-3, 2e-3, 1 / 24000
    a = np.array([[0.0, 1 / cap], [-1 / ind, 0.0]])  # x = [v, i]
    ad, _ = zoh(a, np.zeros((2, 1)), dt)
    x = np.array([750.0, 0.0])
    for _ in range(24000):
        x = ad @ x
    energy = 0.5 * cap * x[0] ** 2 + 0.5 * ind * x[1] ** 2
    assert energy == pytest.approx(0.5 * cap * 750.0**2, rel=1e-9)
