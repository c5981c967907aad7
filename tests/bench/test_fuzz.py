"""The fuzz bench around ied.bench.mutation: throughput and RSS growth figures from its FuzzStats,
a crash or a leak reported as a failed target, and "not measured" when the fuzzer is absent."""

from __future__ import annotations

import sys
import types
from dataclasses import replace

import pytest

from ied.bench import fuzz as fuzzing
from ied.bench.mutation import FuzzStats
from ied.goose import pdu as goose
from ied.security.extension import verify
from ied.security.keys import KeyStore
from ied.sv import pdu as sv

_CLEAN = FuzzStats(cases=fuzzing.QUICK_RUN, seconds=2.0, frames_per_s=10_000.0, decoded=5,
                   rejected=39_995, crashes=0, first_crash=None, first_crash_error=None,
                   rss_before_kb=50_000, rss_after_kb=50_100)


def _fake_fuzzer(monkeypatch: pytest.MonkeyPatch, stats: FuzzStats) -> list[tuple[int, int]]:
    calls: list[tuple[int, int]] = []

    def fake(frames: list[bytes], count: int, seed: int, keys: KeyStore | None = None
             ) -> FuzzStats:
        calls.append((count, seed))
        return stats

    module = types.ModuleType("ied.bench.mutation")
    module.fuzz = fake  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "ied.bench.mutation", module)
    return calls


def test_seeds_are_valid_goose_and_sv() -> None:
    *goose_seeds, sv_seed, signed_goose, signed_sv = fuzzing.seed_frames()
    assert {goose.decode_frame(f).header.vlan_id for f in goose_seeds} == {None, 0x105, 0}
    assert sv.decode_frame(sv_seed).asdus[0].sv_id == "MU01"
    keys = fuzzing.seed_keys()
    assert goose.decode_frame(signed_goose).pdu.gocb_ref == goose.decode_frame(
        goose_seeds[0]).pdu.gocb_ref
    assert verify(signed_goose, keys.ring(goose.decode_frame(signed_goose).pdu.gocb_ref),
                  0.0) is None
    assert verify(signed_sv, keys.ring(sv.decode_frame(signed_sv).asdus[0].sv_id), 0.0) is None


def test_quick_run_with_the_real_fuzzer_gives_sane_figures() -> None:
    rate, memory = fuzzing.run(quick=True)
    assert rate.value > 0 and rate.unit == "frames/s" and rate.met is not None
    assert f"{fuzzing.QUICK_RUN:,} inputs" in rate.detail
    assert memory.unit == "KiB" and memory.reference_value > 0
    assert memory.met == (memory.value <= fuzzing.RSS_GROWTH_LIMIT_KIB)


def test_figures_come_from_the_stats(monkeypatch: pytest.MonkeyPatch) -> None:
    calls = _fake_fuzzer(monkeypatch, _CLEAN)
    rate, memory = fuzzing.run(quick=True)
    assert [count for count, _ in calls] == [fuzzing.WARM_UP, fuzzing.QUICK_RUN]
    assert calls[0][1] != calls[1][1]  # the measured run is not the warm-up replayed
    assert (rate.value, rate.met) == (10_000.0, True)
    assert "0 crashes" in rate.detail and "39,995 DecodeErrors" in rate.detail
    assert "0 refused by the tag check" in rate.detail
    assert (memory.value, memory.reference_value, memory.met) == (100.0, 50_000.0, True)


def test_crash_and_leak_fail_their_targets(monkeypatch: pytest.MonkeyPatch) -> None:
    bad = replace(_CLEAN, crashes=2, first_crash=b"\x01\x02", first_crash_error="IndexError: x",
                  rss_after_kb=_CLEAN.rss_before_kb + fuzzing.RSS_GROWTH_LIMIT_KIB + 1)
    _fake_fuzzer(monkeypatch, bad)
    rate, memory = fuzzing.run(quick=True)
    assert rate.met is False and "first crash IndexError: x on 0102" in rate.detail
    assert memory.met is False


def test_absent_fuzzer_is_not_measured(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "ied.bench.mutation", None)  # import raises ImportError
    figures = fuzzing.run(quick=True)
    assert [f.value for f in figures] == [None, None]
    assert all(f.detail.startswith("not measured: ied.bench.mutation") for f in figures)
