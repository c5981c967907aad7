import pytest
from hypothesis import given
from hypothesis import strategies as st

from ied.protection.curves import CURVES, IdmtCurve, curve
from ied.protection.timer import OperateTimer, first_operate_time

SI = curve("standard inverse/IEC")
VI = curve("very inverse/IEC")
PICKUP = 400.0
RESET = 0.005


def timer(c: IdmtCurve = SI, tms: float = 0.025) -> OperateTimer:
    return OperateTimer(c, PICKUP, tms, RESET)


def t(c: IdmtCurve, current: float, tms: float = 0.025) -> float:
    """Eq. (2) written out, independent of the curve's method."""
    return tms * (c.k / ((current / PICKUP) ** c.alpha - 1) + c.l_factor)


@pytest.mark.parametrize("key", sorted(CURVES))
def test_constant_current_operates_at_eq2_time(key: str) -> None:
    c = CURVES[key]
    tm = timer(c, tms=0.1)
    start = 10.0
    assert tm.update(3 * PICKUP, start) is False
    expected = start + t(c, 3 * PICKUP, 0.1)
    assert tm.next_deadline() == pytest.approx(expected, rel=1e-12)
    assert tm.poll(expected - 1e-6) is False
    assert tm.poll(expected) is True
    assert tm.operated


def test_sampled_constant_current_operates_on_first_sample_past_eq2() -> None:
    tm = timer(VI)
    expected = t(VI, 1200.0)
    period = 1 / 4800
    k = 0
    while not tm.update(1200.0, k * period):
        k += 1
    assert (k - 1) * period < expected <= k * period


def test_step_change_integrates_both_levels() -> None:
    # 600 A for 40% of its operate time, then 1600 A for the remaining 60% of that one's.
    t1, t2 = t(SI, 600.0), t(SI, 1600.0)
    step = 0.4 * t1
    got = first_operate_time(timer(), [(0.0, 600.0), (step, 1600.0)])
    assert got == pytest.approx(step + 0.6 * t2, rel=1e-9)


def test_polls_between_samples_do_not_change_the_result() -> None:
    tm = timer()
    tm.update(900.0, 0.0)
    for k in range(1, 50):
        tm.poll(k * 1e-3)
    assert tm.next_deadline() == pytest.approx(t(SI, 900.0), rel=1e-9)


def test_drop_below_pickup_holds_progress_within_reset_time() -> None:
    t1 = t(SI, 800.0)
    profile = [(0.0, 800.0), (0.5 * t1, 100.0), (0.5 * t1 + 0.004, 800.0)]
    got = first_operate_time(timer(), profile)
    assert got == pytest.approx(t1 + 0.004, rel=1e-9)


def test_reset_after_reset_time_below_pickup() -> None:
    t1 = t(SI, 800.0)
    tm = timer()
    tm.update(800.0, 0.0)
    tm.update(100.0, 0.5 * t1)
    assert tm.progress == pytest.approx(0.5)
    assert tm.next_deadline() == pytest.approx(0.5 * t1 + RESET)
    assert tm.poll(0.5 * t1 + RESET - 1e-6) is False
    assert tm.progress == pytest.approx(0.5)
    tm.poll(0.5 * t1 + RESET)
    assert tm.progress == 0.0
    assert tm.next_deadline() is None
    restart = 0.5 * t1 + 0.006
    tm.update(800.0, restart)
    assert tm.next_deadline() == pytest.approx(restart + t1, rel=1e-9)


def test_reverse_current_counts_as_below_pickup() -> None:
    tm = timer()
    tm.update(-5000.0, 0.0)
    assert tm.next_deadline() is None
    assert tm.poll(100.0) is False


def test_operate_output_holds_until_reset() -> None:
    tm = timer()
    tm.update(2000.0, 0.0)
    due = tm.next_deadline()
    assert due is not None and tm.poll(due)
    assert tm.next_deadline() is None
    assert tm.update(0.0, due + 0.001) is True
    assert tm.poll(due + 0.001 + RESET) is False


def test_time_must_not_go_backwards() -> None:
    tm = timer()
    tm.update(800.0, 1.0)
    with pytest.raises(ValueError, match="backwards"):
        tm.poll(0.5)


@pytest.mark.parametrize(
    ("pickup", "tms", "reset", "match"),
    [(0.0, 0.1, 0.005, "pickup"), (400.0, 2.0, 0.005, "time multiplier"),
     (400.0, 0.1, -1.0, "reset")],
)
def test_bad_settings_are_refused(pickup: float, tms: float, reset: float, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        OperateTimer(SI, pickup, tms, reset)


def test_never_operates_below_pickup() -> None:
    assert first_operate_time(timer(), [(0.0, 390.0), (1.0, 100.0)]) is None


levels = st.floats(PICKUP * 1.2, PICKUP * 20)
profiles = st.lists(st.tuples(st.floats(1e-4, 0.2), levels), min_size=1, max_size=20)


@given(profiles)
def test_varying_current_operates_between_extremes(steps: list[tuple[float, float]]) -> None:
    samples: list[tuple[float, float]] = []
    now = 0.0
    for duration, current in steps:
        samples.append((now, current))
        now += duration
    got = first_operate_time(timer(), samples)
    currents = [c for _, c in samples]
    assert got is not None
    assert t(SI, max(currents)) * (1 - 1e-9) <= got <= t(SI, min(currents)) * (1 + 1e-9)


@given(profiles)
def test_progress_never_decreases_above_pickup(steps: list[tuple[float, float]]) -> None:
    tm, now, last = timer(), 0.0, 0.0
    for duration, current in steps:
        tm.update(current, now)
        assert tm.progress >= last
        last = tm.progress
        now += duration
