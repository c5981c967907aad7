"""Mutation fuzzing of the GOOSE and SV decoders and subscribers.

The contract under test: `decode_frame` (GOOSE and SV) raises nothing but `DecodeError`, and
a subscriber's `receive()` never raises. Inputs are real frames mutated the way broken
devices and attackers break them (bit flips, boundary octets on tags and lengths, cuts,
insertions, deletions, splices) plus plain random bytes. The subscribers are configured for
the seed streams, so mutated frames also reach supervision, not only the decoder; given
keys, a seed stream whose frame carries an IEC 62351-6 extension is configured as secured,
so its mutations reach authentication too.

`fuzz()` is deterministic for a seed apart from its timing and memory figures. The test suite
runs a few thousand cases; the benchmark command runs a million and reports the figures.
"""

from __future__ import annotations

import random
import time
from collections.abc import Callable
from dataclasses import dataclass

from ied.ber import DecodeError
from ied.fleet.usage import rss_kib
from ied.goose import pdu as goose
from ied.goose.stream import GooseStreamConfig
from ied.goose.subscriber import GooseSubscriber
from ied.security.extension import extension_length
from ied.security.keys import KeyStore
from ied.sv import pdu as sv
from ied.sv.stream import SvStreamConfig
from ied.sv.subscriber import SvSubscriber

# Octets that sit on BER boundaries: short/long-form lengths, tag classes, sign bits.
_BOUNDARY = (0x00, 0x01, 0x02, 0x1F, 0x30, 0x60, 0x61, 0x7F, 0x80, 0x81, 0x82, 0x83, 0x84,
             0x85, 0x87, 0x88, 0xA1, 0xA2, 0xAB, 0xFE, 0xFF)
_RANDOM_SHARE = 16           # one input in 16 is random bytes rather than a mutated frame
_MAX_RANDOM_LEN = 200
_ETHER_PREFIXES = (b"\x88\xb8", b"\x88\xba", b"\x81\x00\x80\x00\x88\xb8")


@dataclass(frozen=True, slots=True)
class FuzzStats:
    cases: int
    seconds: float
    frames_per_s: float
    decoded: int                  # inputs some decoder accepted
    rejected: int                 # DecodeErrors raised (GOOSE and SV decoders together)
    crashes: int                  # anything else raised, by a decoder or a subscriber
    first_crash: bytes | None     # the first offending input, to replay
    first_crash_error: str | None
    rss_before_kb: int
    rss_after_kb: int
    auth_rejected: int = 0        # frames of a secured stream the subscribers' tag check refused


def _flip_bit(rng: random.Random, data: bytearray, frames: list[bytes]) -> None:
    if data:
        data[rng.randrange(len(data))] ^= 1 << rng.randrange(8)


def _random_octet(rng: random.Random, data: bytearray, frames: list[bytes]) -> None:
    if data:
        data[rng.randrange(len(data))] = rng.randrange(256)


def _boundary_octet(rng: random.Random, data: bytearray, frames: list[bytes]) -> None:
    if data:
        data[rng.randrange(len(data))] = rng.choice(_BOUNDARY)


def _cut(rng: random.Random, data: bytearray, frames: list[bytes]) -> None:
    del data[rng.randrange(len(data) + 1):]


def _insert(rng: random.Random, data: bytearray, frames: list[bytes]) -> None:
    at = rng.randrange(len(data) + 1)
    data[at:at] = rng.randbytes(rng.randint(1, 8))


def _delete(rng: random.Random, data: bytearray, frames: list[bytes]) -> None:
    if data:
        at = rng.randrange(len(data))
        del data[at:at + rng.randint(1, 8)]


def _duplicate(rng: random.Random, data: bytearray, frames: list[bytes]) -> None:
    if data:
        at = rng.randrange(len(data))
        data[at:at] = data[at:at + rng.randint(1, 16)]


def _splice(rng: random.Random, data: bytearray, frames: list[bytes]) -> None:
    other = rng.choice(frames)
    data[rng.randrange(len(data) + 1):] = other[rng.randrange(len(other) + 1):]


_MUTATIONS: tuple[Callable[[random.Random, bytearray, list[bytes]], None], ...] = (
    _flip_bit, _random_octet, _boundary_octet, _boundary_octet, _cut, _insert, _delete,
    _duplicate, _splice,
)


def mutate(rng: random.Random, frames: list[bytes]) -> bytes:
    """One fuzz input: a seed frame with one to three mutations, or random bytes."""
    if not frames or rng.randrange(_RANDOM_SHARE) == 0:
        body = rng.randbytes(rng.randrange(_MAX_RANDOM_LEN))
        if rng.randrange(2):  # half of them get far enough to reach an APDU decoder
            body = rng.randbytes(12) + rng.choice(_ETHER_PREFIXES) + body
        return body
    data = bytearray(rng.choice(frames))
    for _ in range(rng.randint(1, 3)):
        rng.choice(_MUTATIONS)(rng, data, frames)
    return bytes(data)


def _subscribers(frames: list[bytes], keys: KeyStore | None
                 ) -> tuple[GooseSubscriber, SvSubscriber]:
    """Subscribers that expect every stream found among the seed frames; with `keys`, those
    of signed seeds require a tag."""
    goose_streams: dict[tuple[bytes, int, str], GooseStreamConfig] = {}
    sv_streams: dict[tuple[bytes, int, str], SvStreamConfig] = {}
    for raw in frames:
        try:
            g = goose.decode_frame(raw)
        except DecodeError:
            pass
        else:
            h, p = g.header, g.pdu
            goose_streams[(raw[:6], h.appid, p.gocb_ref)] = GooseStreamConfig(
                raw[:6], h.appid, p.gocb_ref, p.dat_set, p.conf_rev, num_entries=len(p.all_data),
                security_required=keys is not None and extension_length(h) > 0)
        try:
            s = sv.decode_frame(raw)
        except DecodeError:
            continue
        for asdu in s.asdus:
            config = SvStreamConfig(
                raw[:6], s.header.appid, asdu.sv_id, conf_rev=asdu.conf_rev,
                smp_rate=max(asdu.smp_rate or 4800, asdu.smp_cnt + 1),
                security_required=keys is not None and extension_length(s.header) > 0)
            sv_streams[(raw[:6], s.header.appid, asdu.sv_id)] = config
    return (GooseSubscriber(goose_streams.values(), keys=keys),
            SvSubscriber(sv_streams.values(), keys=keys))


def _auth_rejections(*subscribers: GooseSubscriber | SvSubscriber) -> int:
    return sum(n for sub in subscribers for (_, reason), n in sub.counts_by_key.items()
               if reason.startswith("auth-"))


def fuzz(frames: list[bytes], count: int, seed: int, keys: KeyStore | None = None
         ) -> FuzzStats:
    """Run `count` fuzz inputs derived from `frames` (whole Ethernet frames) with `seed`;
    `keys` for the signed ones among them."""
    rng = random.Random(seed)
    goose_sub, sv_sub = _subscribers(frames, keys)
    decoded = rejected = crashes = 0
    first_crash: bytes | None = None
    first_error: str | None = None
    rss_before = rss_kib()
    start, utc_start = time.perf_counter(), time.time()  # keys are judged as of the run
    for i in range(count):
        data = mutate(rng, frames)
        now = i * 0.001  # a fake clock, so TAL and loss timers fire during the run
        utc = utc_start + now
        try:
            for decode in (goose.decode_frame, sv.decode_frame):
                try:
                    decode(data)
                    decoded += 1
                except DecodeError:
                    rejected += 1
            goose_sub.receive(data, now, utc)
            sv_sub.receive(data, now, utc)
            goose_sub.poll(now)
            sv_sub.poll(now)
        except Exception as exc:  # finding these is the point
            crashes += 1
            if first_crash is None:
                first_crash, first_error = data, f"{type(exc).__name__}: {exc}"
    seconds = time.perf_counter() - start
    return FuzzStats(
        cases=count, seconds=seconds, frames_per_s=count / seconds if seconds else 0.0,
        decoded=decoded, rejected=rejected, crashes=crashes, first_crash=first_crash,
        first_crash_error=first_error, rss_before_kb=rss_before, rss_after_kb=rss_kib(),
        auth_rejected=_auth_rejections(goose_sub, sv_sub),
    )
