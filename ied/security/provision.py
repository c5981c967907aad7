"""Key files for a whole substation: keys per control block (gocbRef or svID), fresh from
a random source the caller passes in (`ied keys generate`: the operating system's), so the
module itself stays pure, or derived from a seed so that a test or a lab makes
the same file twice. A derived key is only as secret as its seed: for labs, not for a
substation.

Validity times are POSIX UTC seconds, the clock every IED checks keys on (docs/security.md):
a rotation schedule gives each stream successive keys, each kept valid a while past its
successor's start, so that publishers and subscribers whose UTC clocks differ a little all
accept each other's frames across the change."""

from __future__ import annotations

import hashlib
import hmac
import math
from collections.abc import Callable, Iterable, Sequence

from ied.security.keys import Key, KeyRing, KeyStore
from ied.security.mac import MacAlgorithm

KEY_OCTETS = 32  # SHA-256's output: a longer HMAC key adds nothing, a shorter one weakens it
FIRST_KEY_ID = 1
ALWAYS = ((-math.inf, math.inf),)  # one key, valid at any time


def derived_secret(seed: str, stream: str, key_id: int = FIRST_KEY_ID) -> bytes:
    """The key `key_id` of `stream` under `seed`: HMAC-SHA256(seed, stream name, with
    "#id" after it past the first key), so keys of different streams and ids are unrelated
    and none reveals the seed."""
    message = stream if key_id == FIRST_KEY_ID else f"{stream}#{key_id}"
    return hmac.digest(seed.encode(), message.encode(), hashlib.sha256)


def rotation(start: float, every: float, count: int, overlap: float
             ) -> list[tuple[float, float]]:
    """(valid_from, valid_until) of `count` successive keys from `start`, one every `every`
    seconds; each but the last stays valid `overlap` past its successor's start."""
    if every <= 0 or count < 1 or not 0 <= overlap < every:
        raise ValueError("need every > 0, count >= 1 and 0 <= overlap < every")
    return [(start + i * every, start + (i + 1) * every + (overlap if i < count - 1 else 0.0))
            for i in range(count)]


def provision_keystore(streams: Iterable[str], algorithm: MacAlgorithm, *,
                       seed: str | None = None,
                       random_bytes: Callable[[int], bytes] | None = None,
                       schedule: Sequence[tuple[float, float]] = ALWAYS) -> KeyStore:
    """A KeyStore with a key per entry of `schedule` (ids 1, 2, ... valid over its times)
    for each of `streams`, in their order; keys derived from `seed`, or without one drawn
    from `random_bytes` (the caller's random source, e.g. secrets.token_bytes)."""
    def secret(stream: str, key_id: int) -> bytes:
        if seed is not None:
            return derived_secret(seed, stream, key_id)
        if random_bytes is None:
            raise ValueError("random keys need a random source (random_bytes) or a seed")
        return random_bytes(KEY_OCTETS)

    def ring(stream: str) -> KeyRing:
        ids = range(FIRST_KEY_ID, FIRST_KEY_ID + len(schedule))
        return KeyRing(algorithm, {key_id: Key(key_id, secret(stream, key_id), start, end)
                                   for key_id, (start, end) in zip(ids, schedule, strict=True)})

    return KeyStore({stream: ring(stream) for stream in dict.fromkeys(streams)})
