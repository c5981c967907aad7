"""The latency bench: percentiles, the verdict against the echo, and a short real run in a
lab (both kinds of round trip complete through the echo peer process)."""

from __future__ import annotations

import os
import shutil

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ied.bench import latency
from ied.bench.figures import Timing


@given(st.lists(st.floats(0, 1e6), min_size=1, max_size=200))
def test_percentile_is_a_sample_with_the_right_rank(samples: list[float]) -> None:
    ordered = sorted(samples)
    for q in (1, 50, 99, 100):
        value = latency.percentile(samples, q)
        assert sum(s <= value for s in samples) >= q / 100 * len(samples)
        assert sum(s < value for s in samples) < q / 100 * len(samples)
    assert latency.percentile(samples, 100) == ordered[-1]


def test_figures_compare_goose_with_echo_at_the_same_percentile() -> None:
    echo = [float(x) for x in range(1, 101)]  # p50 50, p99 99
    goose = [x * 1.3 for x in echo[:50]] + [x * 1.31 for x in echo[50:]]
    hop = Timing(median_us=20.0, min_us=18.0, calls=100, repeats=3)
    codec = [x * 1.2 for x in echo]
    samples = latency.Samples(echo, goose, codec, publish=[5.0] * 100, accept=[7.0] * 100)
    p50, p99, floor50, floor99 = latency.figures(samples, gap=0.001, hop=hop)
    assert (p50.value, p50.reference_value) == (50 * 1.3, 50.0) and p50.met
    assert p99.reference_value == 99.0 and p99.ratio == pytest.approx(1.31) and not p99.met
    assert "100 GOOSE and 100 echo rounds" in p50.detail and hop.text() in p50.detail
    assert "publisher.change 5.0 us, accepting subscriber.receive 7.0 us" in p50.detail
    assert floor50.name == latency.FLOOR_NAMES[0] and floor50.met is None
    assert (floor50.value, floor50.reference_value) == (60.0, 50.0)
    assert floor99.ratio == pytest.approx(1.2) and "100 codec-only rounds" in floor99.detail


def test_hop_cost_is_a_positive_timing() -> None:
    hop = latency.hop_cost(quick=True)
    assert 0 < hop.min_us <= hop.median_us and hop.repeats == 3


@pytest.mark.netns
@pytest.mark.skipif(os.geteuid() != 0 or shutil.which("ip") is None,
                    reason="needs root and iproute2 for the lab namespaces")
def test_short_run_in_a_lab_gives_round_trips_of_both_kinds() -> None:
    samples = latency.measure(rounds=30, gap=0.0, batch=10)
    assert len(samples.echo) == len(samples.goose) == len(samples.codec) == 30
    assert len(samples.publish) == 30
    assert all(0 < x < latency.ANSWER_TIMEOUT * 1e6
               for x in samples.echo + samples.goose + samples.codec)
    for total, publish, accept in zip(samples.goose, samples.publish, samples.accept,
                                      strict=True):
        assert 0 < publish + accept < total
