"""The authentication bench: a quick run gives one sign + verify figure per frame and
algorithm, the whole GOOSE hop and a relay's at-rest sample, each against the 50 us target
with its met flag consistent with its value (no timing asserted: the machine decides that)."""

from __future__ import annotations

from ied.bench import security
from ied.security.extension import sign, verify


def test_quick_run_gives_a_figure_per_frame_and_algorithm_the_hop_and_at_rest() -> None:
    figures = security.run(quick=True)
    wanted = [f"sign + verify, {kind}, {a.name}" for kind, _ in security.FRAMES
              for a in security.ALGORITHMS]
    assert [f.name for f in figures] == [*wanted, security.HOP, security.AT_REST]
    for f in figures:
        assert f.unit == "us/frame" and f.value is not None and f.value > 0
        assert f.target == "< 50 us added per hop"
        assert f.met == (f.value < security.TARGET_US)
        assert f.reference_value == security.PAPER_US
        assert f.ratio == security.PAPER_US / f.value
    assert "29 octets added" in figures[0].detail and "45 octets added" in figures[1].detail


def test_the_bench_frames_sign_and_verify_under_both_algorithms() -> None:
    for _, make in security.FRAMES:
        for algorithm in security.ALGORITHMS:
            signed = sign(make(), security.KEY, algorithm)
            assert verify(signed, security.ring(algorithm), 0.0) is None
            other = next(a for a in security.ALGORITHMS if a != algorithm)
            assert verify(signed, security.ring(other), 0.0) is not None
