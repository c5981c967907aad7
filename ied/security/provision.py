"""Key files for a whole substation: one key per control block (gocbRef or svID), fresh
from the operating system's random source, or derived from a seed so that a test or a lab
makes the same file twice. A derived key is only as secret as its seed: for labs, not for a
substation.

The keys carry no validity times: each daemon checks validity on its own communication
clock, and the processes of a fleet do not share one (docs/security.md)."""

from __future__ import annotations

import hashlib
import hmac
import secrets
from collections.abc import Iterable

from ied.security.keys import Key, KeyRing, KeyStore
from ied.security.mac import MacAlgorithm

KEY_OCTETS = 32  # SHA-256's output: a longer HMAC key adds nothing, a shorter one weakens it
FIRST_KEY_ID = 1


def derived_secret(seed: str, stream: str) -> bytes:
    """The key of `stream` under `seed`: HMAC-SHA256(seed, stream name), so keys of
    different streams are unrelated and none reveals the seed."""
    return hmac.digest(seed.encode(), stream.encode(), hashlib.sha256)[:KEY_OCTETS]


def provision(streams: Iterable[str], algorithm: MacAlgorithm, *,
              seed: str | None = None) -> KeyStore:
    """A KeyStore with one key (id 1, valid always) for each of `streams`, in their order;
    random keys unless `seed` is given."""
    def secret(stream: str) -> bytes:
        return secrets.token_bytes(KEY_OCTETS) if seed is None else derived_secret(seed, stream)

    return KeyStore({stream: KeyRing(algorithm, {FIRST_KEY_ID: Key(FIRST_KEY_ID, secret(stream))})
                     for stream in dict.fromkeys(streams)})
