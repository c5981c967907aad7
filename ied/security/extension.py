"""The security extension after the APDU of a GOOSE or SV frame, and signing and checking it.

Frame layout (docs/security.md says what is the standard's and what is ours):

    ... APPID Length Reserved1 Reserved2 | APDU | extension | (Ethernet padding)
        '------ Length counts these -----------'

Reserved1 bits 11..0 carry the extension's length in octets (bit 15 stays the S-bit), so a
receiver that ignores them sees the extension as an Ethernet trailer, as the 61850-8-1
header says bytes after Length are. The extension is BER:

    30 L  80 04 key-id  81 01 algorithm  82 n tag

The tag is the MAC, under the key, of everything from APPID to the end of the APDU, then
the extension up to the tag's own value: the header (with the extension length in
Reserved1), the APDU, the key id and the algorithm are all covered; the Ethernet and
802.1Q headers are not (a switch may rewrite a VLAN tag).
"""

from __future__ import annotations

import hmac
import struct

from ied.ber import DecodeError
from ied.ethernet import HEADER_LEN, Header, parse_header, split_ethernet
from ied.security.keys import Key, KeyRing
from ied.security.mac import BY_CODE, MacAlgorithm
from ied.supervision import Reason

EXTENSION_LENGTH_MASK = 0x0FFF   # Reserved1 bits 11..0
_RESERVED1_AT = 4                # Reserved1's offset from APPID
_PREFIX = struct.Struct(">BBBBIBBBBB")  # 30 L 80 04 key-id 81 01 alg 82 n
_SEQUENCE, _KEY_ID, _ALGORITHM, _TAG = 0x30, 0x80, 0x81, 0x82


def extension_length(header: Header) -> int:
    return header.reserved1 & EXTENSION_LENGTH_MASK


def _prefix(key_id: int, algorithm: MacAlgorithm) -> bytes:
    n = algorithm.tag_length
    return _PREFIX.pack(_SEQUENCE, _PREFIX.size - 2 + n, _KEY_ID, 4, key_id, _ALGORITHM, 1,
                        algorithm.code, _TAG, n)


def sign(frame: bytes, key: Key, algorithm: MacAlgorithm) -> bytes:
    """A whole Ethernet frame with no extension (nothing after Length) -> the same frame
    with Reserved1 announcing the extension and the extension appended."""
    dst, src, rest = split_ethernet(frame)
    header = parse_header(dst, src, rest)
    if header.apdu_stop != len(rest) or extension_length(header):
        raise ValueError("sign takes a frame that ends where its Length says, unsigned")
    prefix = _prefix(key.key_id, algorithm)
    reserved1 = header.reserved1 | (len(prefix) + algorithm.tag_length)
    appid_at = header.apdu_start - HEADER_LEN
    at = appid_at + _RESERVED1_AT
    covered = rest[appid_at:at] + struct.pack(">H", reserved1) + rest[at + 2:] + prefix
    tag = algorithm.tag(key.secret, covered)
    return frame[:12 + appid_at] + covered + tag


def sign_current(frame: bytes, ring: KeyRing, utc: float) -> bytes:
    """sign() with the ring's current key at `utc` (POSIX seconds; rotation picks the key);
    ValueError when no key of the ring is valid then: an unsigned frame would be refused."""
    key = ring.current(utc)
    if key is None:
        raise ValueError(f"no key valid at UTC {utc}")
    return sign(frame, key, ring.algorithm)


def sign_if_keyed(frame: bytes, ring: KeyRing | None, utc: float | None, stream: str) -> bytes:
    """What a publisher of `stream` sends: `frame` as it is without a ring, else signed
    with the ring's current key (sign_current). ValueError for a signed stream without
    `utc`: its key is chosen on the UTC clock only."""
    if ring is None:
        return frame
    if utc is None:
        raise ValueError(f"{stream} is signed: give each frame its utc (POSIX seconds)")
    return sign_current(frame, ring, utc)


def authenticate(rest: bytes, header: Header, ring: KeyRing, utc: float) -> str | None:
    """None when the frame (`rest` from its first EtherType field, `header` parsed from it)
    carries a valid tag under a key of `ring` valid at `utc` (POSIX seconds, the receiver's
    UTC clock); else the Reason why not."""
    length = extension_length(header)
    if length == 0:
        return Reason.AUTH_MISSING
    start = header.apdu_stop
    extension = rest[start:start + length]
    if len(extension) < length or length < _PREFIX.size:
        return Reason.AUTH_TRUNCATED
    seq, seq_len, t_id, l_id, key_id, t_alg, l_alg, code, t_tag, tag_len = (
        _PREFIX.unpack_from(extension))
    if (seq, t_id, l_id, t_alg, l_alg, t_tag) != (_SEQUENCE, _KEY_ID, 4, _ALGORITHM, 1, _TAG):
        return Reason.AUTH_MALFORMED
    if seq_len != length - 2 or tag_len != length - _PREFIX.size:
        return Reason.AUTH_MALFORMED
    algorithm = BY_CODE.get(code)
    if algorithm is None or algorithm != ring.algorithm:
        return Reason.AUTH_WRONG_ALGORITHM
    if tag_len < algorithm.tag_length:
        return Reason.AUTH_TRUNCATED
    if tag_len != algorithm.tag_length:
        return Reason.AUTH_MALFORMED
    key = ring.key(key_id)
    if key is None:
        return Reason.AUTH_UNKNOWN_KEY
    if not key.valid_at(utc):
        return Reason.AUTH_KEY_EXPIRED
    covered = rest[header.apdu_start - HEADER_LEN:start + _PREFIX.size]
    if not hmac.compare_digest(algorithm.tag(key.secret, covered), extension[_PREFIX.size:]):
        return Reason.AUTH_BAD_MAC
    return None


def verify(frame: bytes, ring: KeyRing, utc: float) -> str | None:
    """authenticate() on a whole Ethernet frame; a frame whose header does not parse has no
    extension to check (Reason.AUTH_MISSING is not said of it: its DecodeError is)."""
    dst, src, rest = split_ethernet(frame)
    try:
        header = parse_header(dst, src, rest)
    except DecodeError as exc:
        return exc.reason
    return authenticate(rest, header, ring, utc)
