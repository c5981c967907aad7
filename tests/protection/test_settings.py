import pytest

from ied.protection.settings import CoordinationTimes, ProtectionSettings
from tests.protection.protection_paper import MICROGRID, PAPER


def section(**changes: object) -> dict:
    return {**MICROGRID["protection"], **changes}


def test_project_config_gives_eq1_times() -> None:
    s = ProtectionSettings.from_mapping(MICROGRID["protection"])
    paper = PAPER["coordination_time_ms"]
    assert s.coordination.dt == pytest.approx(paper["dt_min"] / 1000)
    assert s.coordination.relay_reset == pytest.approx(paper["t_relay_reset"] / 1000)
    assert s.coordination.clearing == pytest.approx(
        (paper["t_trip_relay"] + paper["t_cb_operation"] + paper["t_arc_extinction"]) / 1000
    )
    assert s.neighbour_window == pytest.approx(
        MICROGRID["protection"]["neighbour_window_ms"] / 1000)
    assert s.setting_group_tolerance == pytest.approx(0.10)


def test_optional_keys_override_defaults() -> None:
    s = ProtectionSettings.from_mapping(section(pickup_margin=0.8, dropoff_ratio=0.9))
    assert (s.pickup_margin, s.dropoff_ratio) == (0.8, 0.9)
    assert ProtectionSettings.from_mapping(section()).dropoff_ratio == 0.95


def test_missing_key_is_named() -> None:
    broken = section()
    del broken["neighbour_window_ms"]
    with pytest.raises(ValueError, match="missing key 'neighbour_window_ms'"):
        ProtectionSettings.from_mapping(broken)


@pytest.mark.parametrize(
    ("changes", "match"),
    [
        ({"default_curve": "nope/X"}, "unknown IDMT curve"),
        ({"time_multiplier": 3.0}, "time multiplier"),
        ({"setting_group_tolerance": 1.5}, "tolerance"),
        ({"neighbour_window_ms": -1}, "neighbour_window"),
        ({"pickup_margin": 1.2}, "pickup_margin"),
        ({"dropoff_ratio": 0}, "dropoff_ratio"),
        ({"time_multiplier": "fast"}, "could not convert"),
    ],
)
def test_bad_values_are_refused(changes: dict, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        ProtectionSettings.from_mapping(section(**changes))


def test_negative_coordination_time_is_refused() -> None:
    with pytest.raises(ValueError, match="cb_operation"):
        CoordinationTimes(0.004, -0.015, 0.005, 0.005)
