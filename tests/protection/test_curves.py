import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ied.protection.curves import (
    CURVES,
    TIME_MULTIPLIER_MAX,
    TIME_MULTIPLIER_MIN,
    curve,
    validate_time_multiplier,
)
from tests.protection.protection_paper import PAPER

TABLE_II = PAPER["idmt_curves"]
KEYS = [f"{row['name']}/{row['standard']}" for row in TABLE_II]


def eq2(row: dict, multiple: float, tms: float) -> float:
    """Eq. (2) straight from the paper's table, independent of the module's constants."""
    return tms * (row["k"] / (multiple ** row["alpha"] - 1) + row["L"])


def test_library_is_table_ii() -> None:
    assert len(TABLE_II) == 11
    assert sorted(CURVES) == sorted(KEYS)


@pytest.mark.parametrize("row", TABLE_II, ids=KEYS)
@pytest.mark.parametrize("multiple", [1.1, 2.0, 5.0, 10.0, 20.0])
@pytest.mark.parametrize("tms", [TIME_MULTIPLIER_MIN, 0.1, 1.0, TIME_MULTIPLIER_MAX])
def test_operate_time_follows_eq2(row: dict, multiple: float, tms: float) -> None:
    c = CURVES[f"{row['name']}/{row['standard']}"]
    pickup = 400.0
    assert c.operate_time(multiple * pickup, pickup, tms) == pytest.approx(
        eq2(row, multiple, tms), rel=1e-12
    )


def test_iec_standard_inverse_reference_point() -> None:
    # IEC 60255-151: standard inverse at ten times pickup, T = 1, operates in 2.97 s.
    got = curve("standard inverse/IEC").operate_time(10.0, 1.0, 1.0)
    assert got == pytest.approx(2.971, abs=1e-3)


@pytest.mark.parametrize("key", KEYS)
@pytest.mark.parametrize("current", [400.0, 399.0, 0.0, -5000.0])
def test_no_operation_at_or_below_pickup(key: str, current: float) -> None:
    assert CURVES[key].operate_time(current, 400.0, 0.1) == math.inf


@pytest.mark.parametrize("tms", [0.0, 0.024, 1.51, -1.0, math.nan, math.inf])
def test_time_multiplier_outside_range_is_refused(tms: float) -> None:
    with pytest.raises(ValueError, match=r"time multiplier T=.* outside \[0.025, 1.5\]"):
        validate_time_multiplier(tms)
    with pytest.raises(ValueError, match="time multiplier"):
        curve("very inverse/IEC").operate_time(800.0, 400.0, tms)


def test_range_ends_are_accepted() -> None:
    assert validate_time_multiplier(TIME_MULTIPLIER_MIN) == 0.025
    assert validate_time_multiplier(TIME_MULTIPLIER_MAX) == 1.5


def test_pickup_must_be_positive() -> None:
    with pytest.raises(ValueError, match="pickup"):
        curve("very inverse/IEC").operate_time(800.0, 0.0, 0.1)


def test_unknown_curve_lists_known_ones() -> None:
    with pytest.raises(ValueError, match=r"unknown IDMT curve 'inverse/XYZ'.*standard inverse/IEC"):
        curve("inverse/XYZ")


@given(
    key=st.sampled_from(KEYS),
    low=st.floats(1.05, 50.0),
    factor=st.floats(1.01, 10.0),
    tms=st.floats(TIME_MULTIPLIER_MIN, TIME_MULTIPLIER_MAX),
)
def test_more_current_operates_sooner(key: str, low: float, factor: float, tms: float) -> None:
    c = CURVES[key]
    assert c.operate_time(low * factor, 1.0, tms) < c.operate_time(low, 1.0, tms)


@given(key=st.sampled_from(KEYS), multiple=st.floats(1.05, 50.0), tms=st.floats(0.025, 0.75))
def test_time_scales_with_multiplier(key: str, multiple: float, tms: float) -> None:
    c = CURVES[key]
    assert c.operate_time(multiple, 1.0, 2 * tms) == pytest.approx(
        2 * c.operate_time(multiple, 1.0, tms), rel=1e-12
    )
