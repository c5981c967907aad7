import pytest
from hypothesis import given
from hypothesis import strategies as st

from ied.protection.conventional import ConventionalSetting
from ied.protection.timer import first_operate_time
from tests.protection.protection_paper import R12_TABLE, SETTINGS

DT = SETTINGS.coordination.dt
BASE = ConventionalSetting.from_table(R12_TABLE)
TOP = max(R12_TABLE.values())


def standard_inverse(current: float, pickup: float, tms: float) -> float:
    return tms * 0.14 / ((current / pickup) ** 0.02 - 1)


def test_single_setting_is_half_the_lowest_minimum_fault_current() -> None:
    assert BASE.pickup_a == pytest.approx(0.5 * 289.6)
    assert BASE.time_multiplier == 0.025 and BASE.curve == "standard inverse/IEC"
    assert BASE.operate_time(600.0) == pytest.approx(standard_inverse(600.0, BASE.pickup_a, 0.025))


def test_grading_puts_dt_between_downstream_and_upstream() -> None:
    downstream = BASE.operate_time(TOP)
    upstream = BASE.graded(TOP, downstream, DT)
    assert upstream.time_multiplier > BASE.time_multiplier
    assert upstream.operate_time(TOP) == pytest.approx(downstream + DT)


@given(st.sampled_from(sorted(R12_TABLE.values())))
def test_graded_at_the_highest_current_stays_selective_below_it(current: float) -> None:
    upstream = BASE.graded(TOP, BASE.operate_time(TOP), DT)
    assert upstream.operate_time(current) - BASE.operate_time(current) >= DT * (1 - 1e-9)


def test_grading_never_goes_below_the_minimum_multiplier() -> None:
    assert BASE.graded(TOP, 1e-6, 0.0).time_multiplier == 0.025


def test_grading_beyond_the_maximum_multiplier_is_refused() -> None:
    with pytest.raises(ValueError, match="time multiplier"):
        BASE.graded(TOP, 100.0, DT)


def test_timer_runs_the_same_curve() -> None:
    timer = BASE.timer(SETTINGS.coordination.relay_reset)
    assert first_operate_time(timer, [(0.0, 700.0)]) == pytest.approx(BASE.operate_time(700.0))


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [({"pickup_a": 0.0}, "pickup"), ({"pickup_a": 100.0, "time_multiplier": 0.01},
     "time multiplier"), ({"pickup_a": 100.0, "curve": "x/Y"}, "unknown IDMT curve")],
)
def test_bad_settings_are_refused(kwargs: dict, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        ConventionalSetting(**kwargs)


def test_empty_table_is_refused() -> None:
    with pytest.raises(ValueError, match="no minimum fault currents"):
        ConventionalSetting.from_table({})
