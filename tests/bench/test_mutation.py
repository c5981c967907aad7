"""Fuzzing, kept quick: mutated real and golden frames plus random bytes. Only DecodeError may
leave decode_frame (GOOSE and SV), and the subscribers' receive() must never raise. The
million-frame run is the benchmark's, through the same `fuzz()`."""

from __future__ import annotations

import contextlib
import random
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ied.bench import mutation as fuzz_module
from ied.bench.fuzz import seed_frames, seed_keys
from ied.bench.mutation import FuzzStats, fuzz, mutate
from ied.ber import DecodeError
from ied.goose.pdu import decode_frame
from ied.goose.subscriber import GooseSubscriber
from ied.link.pcap import read_pcap
from ied.sv.pdu import decode_frame as decode_sv
from ied.sv.subscriber import SvSubscriber
from tests.golden import G1, G2, G3, S1, S2

GOLDEN = [G1, G2, G3, S1, S2]
CAPTURES = Path(__file__).resolve().parents[2] / ".." / "shared" / "interop-data" / "pcap"
_ANY_DST = bytes.fromhex("010ccd010000")  # for cooked captures, which record no destination


def _frames_of(capture: Path, per_file: int = 40) -> list[bytes]:
    frames = []
    for packet in read_pcap(capture):
        dst, src, rest = packet.l2()
        ethertype = rest[4:6] if rest[:2] == b"\x81\x00" else rest[:2]
        if ethertype in (b"\x88\xb8", b"\x88\xba"):
            frames.append((dst or _ANY_DST) + (src or bytes(6)) + rest)
        if len(frames) == per_file:
            break
    return frames


@pytest.fixture(scope="module")
def real_frames() -> list[bytes]:
    if not CAPTURES.is_dir():
        pytest.skip(f"interop captures not found at {CAPTURES.resolve()}")
    frames = [f for capture in sorted(CAPTURES.iterdir()) for f in _frames_of(capture)]
    if not frames:
        pytest.skip(f"no GOOSE/SV frames in {CAPTURES.resolve()}")
    return frames


def _assert_clean(stats: FuzzStats, count: int) -> None:
    assert stats.crashes == 0, (
        f"{stats.first_crash_error} on {stats.first_crash.hex() if stats.first_crash else ''}")
    assert stats.cases == count
    assert stats.decoded > 0 and stats.rejected > 0
    assert stats.decoded + stats.rejected == 2 * count  # each input through both decoders


def test_mutated_real_frames(real_frames: list[bytes]) -> None:
    _assert_clean(fuzz(real_frames, 3000, seed=61850), 3000)


def test_mutated_golden_frames() -> None:
    stats = fuzz(GOLDEN, 2000, seed=1)
    _assert_clean(stats, 2000)
    assert stats.frames_per_s > 0 and stats.rss_after_kb > 0


def test_mutated_signed_frames_reach_authentication() -> None:
    """Signed seeds of secured streams: mutations that keep dst and APPID are checked for a
    tag, and refused there without a crash; the same seeds without keys are not."""
    stats = fuzz(seed_frames(), 1500, seed=4, keys=seed_keys())
    _assert_clean(stats, 1500)
    assert stats.auth_rejected > 0
    assert fuzz(seed_frames(), 300, seed=4).auth_rejected == 0


def test_random_bytes_only() -> None:
    stats = fuzz([], 1000, seed=2)
    assert stats.crashes == 0 and stats.decoded == 0


def test_fuzz_is_deterministic_for_a_seed() -> None:
    a, b = fuzz(GOLDEN, 300, seed=7), fuzz(GOLDEN, 300, seed=7)
    assert (a.decoded, a.rejected) == (b.decoded, b.rejected)
    rng1, rng2 = random.Random(3), random.Random(3)
    assert [mutate(rng1, GOLDEN) for _ in range(50)] == [mutate(rng2, GOLDEN) for _ in range(50)]


def test_a_crash_is_reported_with_its_input(monkeypatch: pytest.MonkeyPatch) -> None:
    """The harness must be able to fail: a decoder raising IndexError is a crash."""
    real = decode_frame

    def fragile(frame: bytes) -> object:
        if frame not in GOLDEN and len(frame) % 5 == 0:
            raise IndexError("planted")
        return real(frame)

    monkeypatch.setattr(fuzz_module.goose, "decode_frame", fragile)
    stats = fuzz(GOLDEN, 200, seed=3)
    assert stats.crashes > 0
    assert stats.first_crash is not None and len(stats.first_crash) % 5 == 0
    assert stats.first_crash_error == "IndexError: planted"


@settings(max_examples=300)
@given(st.binary(max_size=300))
def test_arbitrary_bytes_only_raise_decode_error(data: bytes) -> None:
    for decode in (decode_frame, decode_sv):
        with contextlib.suppress(DecodeError):
            decode(data)
    GooseSubscriber([]).receive(data, 0.0)
    SvSubscriber([]).receive(data, 0.0)
