from __future__ import annotations

import pytest

from ied.grid.faults import Fault, FaultError, FaultKind


def test_kind_given_as_text_becomes_the_enum() -> None:
    assert Fault("pole_ground", "L12").kind is FaultKind.POLE_GROUND


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"kind": "phase_phase"}, "fault type"),
    ({"position_pct": 101.0}, "position"),
    ({"position_pct": -0.1}, "position"),
    ({"resistance_ohm": -1.0}, "resistance"),
    ({"pole": "N"}, "pole"),
])
def test_impossible_faults_are_refused(kwargs: dict[str, object], message: str) -> None:
    spec: dict[str, object] = {"kind": "pole_pole", "line": "L12", **kwargs}
    with pytest.raises(FaultError, match=message):
        Fault(**spec)  # type: ignore[arg-type]


def test_segments_split_the_line_at_the_fault() -> None:
    a, b = Fault(FaultKind.POLE_POLE, "L12", 30.0).segment_lengths(5.0, 0.001)
    assert (a, b) == pytest.approx((1.5, 3.5))


def test_a_fault_at_the_line_end_keeps_a_stub_to_the_breaker() -> None:
    a, b = Fault(FaultKind.POLE_POLE, "L12", 100.0).segment_lengths(5.0, 0.001)
    assert a == pytest.approx(5.0)
    assert b == pytest.approx(0.001)
