"""The fuzz bench around ied.goose.fuzz: throughput and RSS growth figures, a crash reported
as a failed target, and a clear "not measured" when the fuzzer is absent."""

from __future__ import annotations

import sys
import types
from collections.abc import Callable

import pytest

from ied.bench import fuzzing
from ied.goose.pdu import decode_frame


def _fake_fuzzer(monkeypatch: pytest.MonkeyPatch, fuzz: Callable[..., object]) -> list[tuple]:
    calls: list[tuple] = []

    def recording(frames: list[bytes], count: int, seed: int) -> object:
        calls.append((len(frames), count, seed))
        return fuzz(frames, count, seed)

    module = types.ModuleType("ied.goose.fuzz")
    module.fuzz = recording  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "ied.goose.fuzz", module)
    return calls


def test_seed_frames_are_valid_goose() -> None:
    frames = fuzzing.seed_frames()
    assert len({decode_frame(f).header.vlan_id for f in frames}) == 3  # untagged, 0x105, 0


def test_rss_is_read_from_proc() -> None:
    before = fuzzing.rss_kib()
    ballast = bytearray(64 * 1024 * 1024)
    ballast[:: 4096] = b"\x01" * len(ballast[:: 4096])  # touch every page
    assert fuzzing.rss_kib() - before >= 60 * 1024
    del ballast


def test_quick_run_reports_rate_and_growth(monkeypatch: pytest.MonkeyPatch) -> None:
    calls = _fake_fuzzer(monkeypatch, lambda frames, count, seed: f"{count} done")
    rate, memory = fuzzing.run(quick=True)
    assert [c[1] for c in calls] == [1000, fuzzing.QUICK_RUN]  # warm-up, then the run
    assert rate.value > 0 and rate.met and f"{fuzzing.QUICK_RUN} done" in rate.detail
    assert memory.unit == "KiB" and memory.met == (memory.value <= fuzzing.RSS_GROWTH_LIMIT_KIB)


def test_leak_fails_the_memory_target(monkeypatch: pytest.MonkeyPatch) -> None:
    kept: list[bytearray] = []

    def leaky(frames: list[bytes], count: int, seed: int) -> None:
        if count == fuzzing.QUICK_RUN:
            kept.append(bytearray(b"\x01" * (8 * 1024 * 1024)))

    _fake_fuzzer(monkeypatch, leaky)
    _, memory = fuzzing.run(quick=True)
    assert memory.value >= 8 * 1024 - 64 and memory.met is False


def test_crash_is_a_failed_figure(monkeypatch: pytest.MonkeyPatch) -> None:
    def crashing(frames: list[bytes], count: int, seed: int) -> None:
        if count == fuzzing.QUICK_RUN:
            raise IndexError("decoder read past the buffer")

    _fake_fuzzer(monkeypatch, crashing)
    (figure,) = fuzzing.run(quick=True)
    assert figure.met is False and "IndexError: decoder read past the buffer" in figure.detail


def test_absent_fuzzer_is_not_measured(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "ied.goose.fuzz", None)  # import raises ImportError
    figures = fuzzing.run(quick=True)
    assert [f.value for f in figures] == [None, None]
    assert all(f.detail.startswith("not measured: ied.goose.fuzz") for f in figures)
