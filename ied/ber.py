"""ASN.1 BER primitives (X.690) for GOOSE and Sampled Values.

Encoding is minimal (definite, shortest lengths, minimal integers). Decoding is lenient where
real devices are (padded integers, long-form lengths) and strict where bytes lie (lengths that
run past their container). Decoders raise nothing but `DecodeError`, whose `reason` is a short
stable code that is counted and reported.
"""

from __future__ import annotations

from ied.errors import UsageError


class DecodeError(UsageError, ValueError):
    """Bytes that are not a valid encoding; `reason` is a stable short code. Bad input
    (exit 2): the bytes came from a file or the wire."""

    def __init__(self, reason: str, detail: str = "", offset: int | None = None) -> None:
        self.reason = reason
        self.detail = detail
        self.offset = offset
        where = f" at byte {offset}" if offset is not None else ""
        super().__init__(f"{reason}{where}: {detail}" if detail else f"{reason}{where}")

    def shifted(self, by: int) -> DecodeError:
        """The same error with its offset moved, for a decoder that saw a slice of the input."""
        return DecodeError(self.reason, self.detail, None if self.offset is None else
                           self.offset + by)


def encode_length(n: int) -> bytes:
    if n < 0x80:
        return bytes((n,))
    body = n.to_bytes((n.bit_length() + 7) // 8, "big")
    return bytes((0x80 | len(body),)) + body


def tlv(tag: int, content: bytes) -> bytes:
    """One TLV with a single-byte tag (all GOOSE/SV tags are single-byte)."""
    n = len(content)
    if n < 0x80:
        return bytes((tag, n)) + content
    return bytes((tag,)) + encode_length(n) + content


def encode_signed(value: int) -> bytes:
    """Minimal two's-complement content octets of an INTEGER.

    A negative value needs the bits of its one's complement (~value) plus a sign bit, so
    -128 is one octet (0x80), not two (0xFF 0x80).
    """
    return value.to_bytes((value if value >= 0 else ~value).bit_length() // 8 + 1, "big",
                          signed=True)


def encode_unsigned(value: int) -> bytes:
    """Content octets of a non-negative INTEGER (a leading 0 where the top bit is set)."""
    if value < 0:
        raise ValueError(f"unsigned value {value} is negative")
    return value.to_bytes(value.bit_length() // 8 + 1, "big")


def decode_signed(buf: bytes, start: int, stop: int) -> int:
    if stop <= start:
        raise DecodeError("zero-length-integer", "INTEGER with no content octets", start)
    return int.from_bytes(buf[start:stop], "big", signed=True)


def decode_unsigned(buf: bytes, start: int, stop: int) -> int:
    """A non-negative INTEGER; padded forms (leading zero octets) are accepted."""
    if stop <= start:
        raise DecodeError("zero-length-integer", "INTEGER with no content octets", start)
    if buf[start] & 0x80:
        raise DecodeError("negative-unsigned", "unsigned field holds a negative INTEGER", start)
    return int.from_bytes(buf[start:stop], "big")


def read_header(buf: bytes, pos: int, end: int) -> tuple[int, int, int]:
    """Read the tag and length at `pos`; return (tag, content start, content stop).

    The content must end within `end`. Multi-byte tags do not occur in GOOSE/SV and are
    rejected as unknown.
    """
    if pos + 2 > end:
        raise DecodeError("truncated", "TLV header runs past its container", pos)
    tag = buf[pos]
    if tag & 0x1F == 0x1F:
        raise DecodeError("unknown-tag", f"multi-byte tag 0x{tag:02X}", pos)
    n = buf[pos + 1]
    pos += 2
    if n & 0x80:
        count = n & 0x7F
        if count == 0:
            raise DecodeError("indefinite-length", "indefinite lengths are not allowed", pos - 1)
        if pos + count > end:
            raise DecodeError("truncated", "long-form length runs past its container", pos - 1)
        if count > 4:
            raise DecodeError("bad-length", f"long-form length of {count} octets", pos - 1)
        n = int.from_bytes(buf[pos : pos + count], "big")
        pos += count
    stop = pos + n
    if stop > end:
        raise DecodeError(
            "length-overrun", f"tag 0x{tag:02X} length {n} runs past its container", pos
        )
    return tag, pos, stop
