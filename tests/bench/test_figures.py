"""The figure model: timing with repeats, the speed-up verdict, both renderings."""

from __future__ import annotations

import json

from ied.bench.figures import Figure, Timing, render_text, speedup, time_call, time_pair


def test_time_call_reports_per_call_microseconds_over_repeats() -> None:
    calls = []
    timing = time_call(lambda: calls.append(1), budget=0.001, repeat=3)
    assert timing.repeats == 3 and timing.calls >= 10
    assert len(calls) == 10 + 3 * timing.calls  # the probe, then every repeat
    assert 0 < timing.min_us <= timing.median_us


def test_time_pair_times_both_in_alternating_repeats() -> None:
    order: list[str] = []
    first, second = time_pair(lambda: order.append("a"), lambda: order.append("b"),
                              budget=0.001, repeat=3)
    assert (first.repeats, second.repeats) == (3, 3)
    runs = [kind for i, kind in enumerate(order) if i == 0 or order[i - 1] != kind]
    assert runs == ["a", "b"] + ["a", "b"] * 3  # the two probes, then alternating repeats
    assert order.count("a") == 10 + 3 * first.calls
    assert order.count("b") == 10 + 3 * second.calls


def test_speedup_is_met_only_at_the_target_ratio() -> None:
    ours = Timing(median_us=2.0, min_us=1.5, calls=10, repeats=3)
    at_target = speedup("encode", ours, "them", Timing(20.0, 19.0, 10, 3), target=10)
    below = speedup("encode", ours, "them", Timing(19.9, 19.0, 10, 3), target=10)
    assert at_target.ratio == 10.0 and at_target.met
    assert below.met is False and below.ratio < 10
    assert at_target.value == 2.0 and at_target.reference_value == 20.0


def test_renderings_name_reference_target_and_verdict() -> None:
    figures = [
        speedup("decode", Timing(1.0, 1.0, 10, 3), "open61850", Timing(30.0, 29.0, 10, 3), 8),
        Figure("latency p50", 100.0, "us", "echo", 90.0, 100 / 90, "<= 1.3x the echo", True),
        Figure("scapy", None, "us/frame", "scapy", target=">= 25x faster",
               detail="not measured: no layer"),
    ]
    text = render_text(figures)
    assert "decode: 1.000 us/frame | open61850: 30.000 us/frame | ratio 30.00" in text
    assert "target >= 8x faster: MET" in text
    assert "scapy: n/a" in text and "not measured: no layer" in text
    assert "target >= 25x faster: not measured" in text
    records = [json.loads(json.dumps(f.as_json())) for f in figures]
    assert [r["met"] for r in records] == [True, True, None]
    assert records[0]["reference"] == "open61850" and records[2]["value"] is None
