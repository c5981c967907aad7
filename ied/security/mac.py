"""The MAC algorithms of IEC 62351-6 for GOOSE and SV that the stdlib can compute:
HMAC-SHA256 in full (32 octets) and truncated to its first 128 bits (16 octets)."""

from __future__ import annotations

import hashlib
import hmac
from dataclasses import dataclass

from ied.errors import UsageError


@dataclass(frozen=True, slots=True)
class MacAlgorithm:
    name: str          # as a key file spells it
    code: int          # the octet the extension carries (our numbering, docs/security.md)
    tag_length: int    # octets of the tag on the wire

    def tag(self, key: bytes, message: bytes) -> bytes:
        return hmac.digest(key, message, hashlib.sha256)[:self.tag_length]


HMAC_SHA256_128 = MacAlgorithm("hmac-sha256-128", 1, 16)
HMAC_SHA256 = MacAlgorithm("hmac-sha256", 2, 32)
BY_CODE = {a.code: a for a in (HMAC_SHA256_128, HMAC_SHA256)}
_BY_NAME = {a.name: a for a in BY_CODE.values()}


def algorithm_named(name: str) -> MacAlgorithm:
    try:
        return _BY_NAME[name]
    except KeyError:
        raise UsageError(f"unknown MAC algorithm {name!r}; known: "
                         f"{', '.join(sorted(_BY_NAME))}") from None
