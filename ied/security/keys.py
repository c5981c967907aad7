"""Keys per control block (gocbRef or svID), with key ids and rotation.

A ring holds one stream's keys, each valid over [valid_from, valid_until) in POSIX UTC
seconds: the IED's own UTC clock (PTP/SNTP time), the clock IEC 62351-9 key management
assumes, and the one every process on a host shares; the communication clock `now` differs
per process and is never compared with a key's times. The times are arguments, so this
stays pure. The publisher signs with the current key: of those valid at `utc`, the one
valid from the latest. A subscriber accepts every key valid at `utc`, so the previous key,
kept valid a while past the next one's start, covers a rotation during which publishers
switch at slightly different moments.

The key file is YAML, one entry per stream:

    "R12PROT/LLN0$GO$gcbStatus":
      algorithm: hmac-sha256-128        # or hmac-sha256
      keys:
        - {id: 1, key: <hex, 16 octets or more>, valid_until: 1767225600}  # 2026-01-01Z
        - {id: 2, key: <hex>, valid_from: 1767222000}   # an hour of overlap
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from ied.errors import UsageError
from ied.security.mac import HMAC_SHA256_128, MacAlgorithm, algorithm_named

MIN_KEY_OCTETS = 16   # RFC 2104: a key shorter than the tag weakens it
KEY_ID_MAX = 2**32 - 1


@dataclass(frozen=True, slots=True)
class Key:
    key_id: int
    secret: bytes
    valid_from: float = -math.inf
    valid_until: float = math.inf

    def valid_at(self, utc: float) -> bool:
        return self.valid_from <= utc < self.valid_until


@dataclass(frozen=True, slots=True)
class KeyRing:
    """One stream's keys and the algorithm its tags use."""

    algorithm: MacAlgorithm = HMAC_SHA256_128
    keys: Mapping[int, Key] = field(default_factory=dict)

    def key(self, key_id: int) -> Key | None:
        return self.keys.get(key_id)

    def current(self, utc: float) -> Key | None:
        """The key to sign with at `utc`, or None when no key is valid then."""
        valid = [k for k in self.keys.values() if k.valid_at(utc)]
        return max(valid, key=lambda k: (k.valid_from, k.key_id), default=None)


@dataclass(frozen=True, slots=True)
class KeyStore:
    rings: Mapping[str, KeyRing] = field(default_factory=dict)

    def ring(self, stream: str) -> KeyRing:
        """The stream's keys; an empty ring (every key id unknown) for a stream not listed."""
        return self.rings.get(stream, _EMPTY)

    def lists(self, stream: str) -> bool:
        return stream in self.rings


_EMPTY = KeyRing()


def _key(stream: str, entry: object) -> Key:
    if not isinstance(entry, dict) or not {"id", "key"} <= entry.keys():
        raise UsageError(f"{stream}: each key needs an id and a key (hex)")
    unknown = entry.keys() - {"id", "key", "valid_from", "valid_until"}
    if unknown:
        raise UsageError(f"{stream}: unknown key field(s) {', '.join(sorted(unknown))}")
    key_id = entry["id"]
    if not isinstance(key_id, int) or not 0 <= key_id <= KEY_ID_MAX:
        raise UsageError(f"{stream}: key id {key_id!r} is not an integer in 0..{KEY_ID_MAX}")
    try:
        secret = bytes.fromhex(str(entry["key"]))
    except ValueError:
        raise UsageError(f"{stream}: key {key_id} is not hexadecimal") from None
    if len(secret) < MIN_KEY_OCTETS:
        raise UsageError(f"{stream}: key {key_id} has {len(secret)} octets, fewer than "
                         f"{MIN_KEY_OCTETS}")
    times = [entry.get(name, default) for name, default in
             (("valid_from", -math.inf), ("valid_until", math.inf))]
    if not all(isinstance(t, int | float) and not isinstance(t, bool) for t in times):
        raise UsageError(f"{stream}: key {key_id}: valid_from/valid_until must be numbers")
    if times[0] >= times[1]:
        raise UsageError(f"{stream}: key {key_id} is valid from {times[0]} until {times[1]}: "
                         "never")
    return Key(key_id, secret, float(times[0]), float(times[1]))


def _ring(stream: str, entry: object) -> KeyRing:
    if not isinstance(entry, dict) or not isinstance(entry.get("keys"), list):
        raise UsageError(f"{stream}: expected a mapping with a list of keys")
    keys: dict[int, Key] = {}
    for item in entry["keys"]:
        key = _key(stream, item)
        if key.key_id in keys:
            raise UsageError(f"{stream}: key id {key.key_id} is given twice")
        keys[key.key_id] = key
    return KeyRing(algorithm_named(str(entry.get("algorithm", HMAC_SHA256_128.name))), keys)


def parse_keystore(text: str, source: str = "key file") -> KeyStore:
    """A KeyStore from the YAML text of a key file; UsageError naming what is wrong."""
    try:
        data = yaml.safe_load(text)
        if not isinstance(data, dict):
            raise UsageError("expected a mapping of control block -> keys")
        return KeyStore({str(stream): _ring(str(stream), entry) for stream, entry in data.items()})
    except yaml.YAMLError as exc:
        raise UsageError(f"{source}: not YAML ({exc.__class__.__name__})") from None
    except UsageError as exc:
        raise UsageError(f"{source}: {exc}") from None


def dump_keystore(store: KeyStore) -> str:
    """The key file's YAML text for `store`: what parse_keystore reads back as it."""
    def entry(key: Key) -> dict[str, object]:
        fields: dict[str, object] = {"id": key.key_id, "key": key.secret.hex()}
        for name, value in (("valid_from", key.valid_from), ("valid_until", key.valid_until)):
            if math.isfinite(value):
                fields[name] = value
        return fields

    return yaml.safe_dump({stream: {"algorithm": ring.algorithm.name,
                                    "keys": [entry(k) for k in ring.keys.values()]}
                           for stream, ring in store.rings.items()}, sort_keys=False)


def load_keystore(path: Path) -> KeyStore:
    """parse_keystore of a file (the one edge of this package that does I/O)."""
    try:
        text = path.read_text()
    except OSError as exc:
        raise UsageError(f"key file {path}: {exc.strerror}") from None
    return parse_keystore(text, str(path))
