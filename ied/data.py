"""Typed MMS `Data` values (ISO 9506 / IEC 61850-8-1) as carried in GOOSE allData.

A value is `Data(type, value)`: the type name keeps what Python types lose (integer vs
unsigned, float32 vs float64, bit-string padding), so a decode/encode round trip is exact.
Python representations:

  array, structure        tuple[Data, ...]
  boolean                 bool
  bit-string, booleanArray BitString (bits as a '0'/'1' string, first bit first)
  integer, unsigned, bcd  int
  float32, float64, real  float
  octet-string            bytes
  visible-string, mMSString, generalized-time   str
  binary-time             bytes (4 octets: ms of day, or 6: plus days since 1984-01-01)
  objId                   tuple[int, ...]
  utc-time                UtcTime
"""

from __future__ import annotations

import math
import struct
from datetime import UTC, datetime
from typing import NamedTuple

from ied.ber import (
    DecodeError,
    decode_signed,
    decode_unsigned,
    encode_signed,
    encode_unsigned,
    read_header,
    tlv,
)

TAG_ARRAY = 0xA1
TAG_STRUCTURE = 0xA2
# Some encoders send array/structure with the primitive-form bit; Wireshark reads them alike.
TAG_ARRAY_PRIMITIVE = 0x81
TAG_STRUCTURE_PRIMITIVE = 0x82
TAG_BOOLEAN = 0x83
TAG_BIT_STRING = 0x84
TAG_INTEGER = 0x85
TAG_UNSIGNED = 0x86
TAG_FLOAT = 0x87
TAG_REAL = 0x88
TAG_OCTET_STRING = 0x89
TAG_VISIBLE_STRING = 0x8A
TAG_GENERALIZED_TIME = 0x8B
TAG_BINARY_TIME = 0x8C
TAG_BCD = 0x8D
TAG_BOOLEAN_ARRAY = 0x8E
TAG_OBJ_ID = 0x8F
TAG_MMS_STRING = 0x90
TAG_UTC_TIME = 0x91

_FRACTION_SCALE = 1 << 24


class UtcTime(NamedTuple):
    """IEC 61850 UtcTime: seconds since 1970, 24-bit fraction of a second, quality octet."""

    seconds: int
    fraction: int
    quality: int = 0

    @classmethod
    def from_timestamp(cls, ts: float, quality: int = 0x0A) -> UtcTime:
        """From a POSIX time; quality 0x0A = 10 bits of accuracy, clock synchronised."""
        seconds = math.floor(ts)
        fraction = round((ts - seconds) * _FRACTION_SCALE)
        if fraction >= _FRACTION_SCALE:
            seconds, fraction = seconds + 1, 0
        return cls(seconds, fraction, quality)

    @classmethod
    def from_bytes(cls, raw: bytes) -> UtcTime:
        return cls(int.from_bytes(raw[0:4], "big"), int.from_bytes(raw[4:7], "big"), raw[7])

    def to_bytes(self) -> bytes:
        return (
            self.seconds.to_bytes(4, "big")
            + self.fraction.to_bytes(3, "big")
            + bytes((self.quality,))
        )

    def timestamp(self) -> float:
        return self.seconds + self.fraction / _FRACTION_SCALE

    def isoformat(self) -> str:
        """ISO 8601 UTC with microseconds, e.g. 2026-12-12T01:02:03.456789Z."""
        micros = self.fraction * 1_000_000 // _FRACTION_SCALE
        dt = datetime.fromtimestamp(self.seconds, UTC).replace(microsecond=micros)
        return dt.strftime("%Y-%m-%dT%H:%M:%S.%fZ")


class BitString(NamedTuple):
    """A BER BIT STRING: `bits` is the string of bits, first (most significant) bit first."""

    bits: str

    @classmethod
    def from_content(cls, padding: int, octets: bytes) -> BitString:
        if not octets:
            return cls("")
        all_bits = bin(int.from_bytes(octets, "big"))[2:].zfill(8 * len(octets))
        return cls(all_bits[: len(all_bits) - padding])

    def content(self) -> bytes:
        """Content octets: the unused-bit count, then the bits padded with zeros."""
        n = len(self.bits)
        if n == 0:
            return b"\x00"
        padding = (-n) % 8
        value = int(self.bits, 2) << padding
        return bytes((padding,)) + value.to_bytes((n + padding) // 8, "big")


class Data(NamedTuple):
    type: str
    value: object


def boolean(value: bool) -> Data:
    return Data("boolean", value)


def integer(value: int) -> Data:
    return Data("integer", value)


def unsigned(value: int) -> Data:
    return Data("unsigned", value)


def float32(value: float) -> Data:
    return Data("float32", value)


def structure(*members: Data) -> Data:
    return Data("structure", tuple(members))


# --- encoding ------------------------------------------------------------------------------

def _encode_real(value: float) -> bytes:
    """X.690 REAL content: binary base 2, or the special values."""
    if value == 0.0:
        return b"\x43" if math.copysign(1.0, value) < 0 else b""
    if math.isnan(value):
        return b"\x42"
    if math.isinf(value):
        return b"\x40" if value > 0 else b"\x41"
    mantissa, exponent = math.frexp(abs(value))
    m = int(mantissa * (1 << 53))
    exponent -= 53
    while m and not m & 1:
        m >>= 1
        exponent += 1
    exp_octets = encode_signed(exponent)
    if len(exp_octets) > 3:
        raise ValueError(f"REAL exponent of {value} out of range")
    first = 0x80 | (0x40 if value < 0 else 0) | (len(exp_octets) - 1)
    return bytes((first,)) + exp_octets + m.to_bytes((m.bit_length() + 7) // 8, "big")


def _encode_obj_id(arcs: tuple[int, ...]) -> bytes:
    if len(arcs) < 2 or arcs[0] > 2 or (arcs[0] < 2 and arcs[1] >= 40):
        raise ValueError(f"invalid object identifier {arcs}")
    out = bytearray()
    for arc in (arcs[0] * 40 + arcs[1], *arcs[2:]):
        chunk = [arc & 0x7F]
        arc >>= 7
        while arc:
            chunk.append(0x80 | (arc & 0x7F))
            arc >>= 7
        out.extend(reversed(chunk))
    return bytes(out)


def encode_data(item: Data) -> bytes:
    """One Data value as a BER TLV."""
    kind, value = item
    if kind == "boolean":
        return b"\x83\x01\xff" if value else b"\x83\x01\x00"
    if kind == "integer":
        return tlv(TAG_INTEGER, encode_signed(value))  # type: ignore[arg-type]
    if kind == "unsigned":
        return tlv(TAG_UNSIGNED, encode_unsigned(value))  # type: ignore[arg-type]
    if kind == "bit-string":
        return tlv(TAG_BIT_STRING, value.content())  # type: ignore[union-attr]
    if kind == "float32":
        return b"\x87\x05\x08" + struct.pack(">f", value)
    if kind == "float64":
        return b"\x87\x09\x0b" + struct.pack(">d", value)
    if kind in ("structure", "array"):
        body = b"".join([encode_data(member) for member in value])  # type: ignore[union-attr]
        return tlv(TAG_STRUCTURE if kind == "structure" else TAG_ARRAY, body)
    if kind == "octet-string":
        return tlv(TAG_OCTET_STRING, value)  # type: ignore[arg-type]
    if kind == "visible-string":
        return tlv(TAG_VISIBLE_STRING, value.encode("ascii"))  # type: ignore[union-attr]
    if kind == "mMSString":
        return tlv(TAG_MMS_STRING, value.encode("utf-8"))  # type: ignore[union-attr]
    if kind == "utc-time":
        return tlv(TAG_UTC_TIME, value.to_bytes())  # type: ignore[union-attr]
    if kind == "binary-time":
        return tlv(TAG_BINARY_TIME, value)  # type: ignore[arg-type]
    if kind == "bcd":
        return tlv(TAG_BCD, encode_unsigned(value))  # type: ignore[arg-type]
    if kind == "booleanArray":
        return tlv(TAG_BOOLEAN_ARRAY, value.content())  # type: ignore[union-attr]
    if kind == "real":
        return tlv(TAG_REAL, _encode_real(value))  # type: ignore[arg-type]
    if kind == "objId":
        return tlv(TAG_OBJ_ID, _encode_obj_id(value))  # type: ignore[arg-type]
    if kind == "generalized-time":
        return tlv(TAG_GENERALIZED_TIME, value.encode("ascii"))  # type: ignore[union-attr]
    raise ValueError(f"unknown Data type {kind!r}")


# --- decoding ------------------------------------------------------------------------------

def _decode_bits(buf: bytes, start: int, stop: int) -> BitString:
    if stop <= start:
        raise DecodeError("bad-bit-string", "BIT STRING without its unused-bits octet", start)
    padding = buf[start]
    if padding > 7 or (padding and stop - start == 1):
        raise DecodeError("bad-bit-string-padding", f"{padding} unused bits", start)
    octets = buf[start + 1 : stop]
    if padding and octets[-1] & ((1 << padding) - 1):
        raise DecodeError("bad-bit-string-padding", "unused bits are not zero", start)
    return BitString.from_content(padding, octets)


def _decode_real(buf: bytes, start: int, stop: int) -> float:
    if stop == start:
        return 0.0
    first = buf[start]
    if first & 0x80:
        bits_per_digit = (1, 3, 4, 0)[(first >> 4) & 0x03]
        if not bits_per_digit:
            raise DecodeError("bad-real", "reserved REAL base", start)
        scale = (first >> 2) & 0x03
        pos = start + 1
        exp_len = (first & 0x03) + 1
        if exp_len == 4:
            if pos >= stop:
                raise DecodeError("bad-real", "REAL exponent length missing", start)
            exp_len = buf[pos]
            pos += 1
        if exp_len == 0 or pos + exp_len >= stop:
            raise DecodeError("bad-real", "REAL exponent runs past its content", start)
        exponent = int.from_bytes(buf[pos : pos + exp_len], "big", signed=True) * bits_per_digit
        mantissa = int.from_bytes(buf[pos + exp_len : stop], "big") << scale
        # A mantissa wider than a double is cut to 64 bits first, so float() cannot overflow
        # when a large exponent of the opposite sign brings the value back into range.
        cut = max(0, mantissa.bit_length() - 64)
        try:
            value = math.ldexp(float(mantissa >> cut), exponent + cut)
        except OverflowError:
            value = math.inf
        return -value if first & 0x40 else value
    if first & 0x40:
        specials = {0x40: math.inf, 0x41: -math.inf, 0x42: math.nan, 0x43: -0.0}
        if first not in specials or stop - start != 1:
            raise DecodeError("bad-real", f"unknown REAL special value 0x{first:02X}", start)
        return specials[first]
    digits = bytes(buf[start + 1 : stop])
    if not digits:
        return 0.0  # a lone decimal-form octet: Wireshark and devices read it as zero
    try:
        return float(digits.decode("ascii").replace(",", "."))
    except (UnicodeDecodeError, ValueError):
        raise DecodeError("bad-real", "REAL decimal form does not parse", start) from None


def _decode_obj_id(buf: bytes, start: int, stop: int) -> tuple[int, ...]:
    if stop <= start or buf[stop - 1] & 0x80:
        raise DecodeError("bad-obj-id", "OBJECT IDENTIFIER is empty or ends mid-arc", start)
    arcs: list[int] = []
    arc = 0
    for octet in buf[start:stop]:
        arc = (arc << 7) | (octet & 0x7F)
        if not octet & 0x80:
            arcs.append(arc)
            arc = 0
    first = arcs[0]
    head = (first // 40, first % 40) if first < 80 else (2, first - 80)
    return (*head, *arcs[1:])


def _decode_text(buf: bytes, start: int, stop: int, codec: str) -> str:
    try:
        return bytes(buf[start:stop]).decode(codec)
    except UnicodeDecodeError:
        raise DecodeError("bad-string", f"string is not valid {codec}", start) from None


def decode_data_sequence(buf: bytes, pos: int, stop: int, depth: int = 0) -> tuple[Data, ...]:
    """Decode the Data TLVs that fill buf[pos:stop]."""
    if depth > 16:
        raise DecodeError("too-deep", "Data nested more than 16 levels", pos)
    out: list[Data] = []
    append = out.append
    while pos < stop:
        tag, start, end = read_header(buf, pos, stop)
        if tag == TAG_BOOLEAN:
            if end - start != 1:
                raise DecodeError("bad-boolean", "BOOLEAN content is not one octet", pos)
            append(Data("boolean", buf[start] != 0))
        elif tag == TAG_BIT_STRING:
            append(Data("bit-string", _decode_bits(buf, start, end)))
        elif tag == TAG_INTEGER:
            append(Data("integer", decode_signed(buf, start, end)))
        elif tag == TAG_UNSIGNED:
            append(Data("unsigned", decode_unsigned(buf, start, end)))
        elif tag == TAG_FLOAT:
            n = end - start
            if n == 5 and buf[start] == 8:
                append(Data("float32", struct.unpack_from(">f", buf, start + 1)[0]))
            elif n == 9 and buf[start] == 11:
                append(Data("float64", struct.unpack_from(">d", buf, start + 1)[0]))
            else:
                raise DecodeError("bad-float", "floating-point is neither float32 nor 64", pos)
        elif tag in (TAG_STRUCTURE, TAG_ARRAY, TAG_STRUCTURE_PRIMITIVE, TAG_ARRAY_PRIMITIVE):
            members = decode_data_sequence(buf, start, end, depth + 1)
            kind = "structure" if tag & 0x1F == TAG_STRUCTURE & 0x1F else "array"
            append(Data(kind, members))
        elif tag == TAG_OCTET_STRING:
            append(Data("octet-string", bytes(buf[start:end])))
        elif tag == TAG_VISIBLE_STRING:
            append(Data("visible-string", _decode_text(buf, start, end, "ascii")))
        elif tag == TAG_UTC_TIME:
            if end - start != 8:
                raise DecodeError("bad-utc-time", "utc-time is not 8 octets", pos)
            append(Data("utc-time", UtcTime.from_bytes(bytes(buf[start:end]))))
        elif tag == TAG_MMS_STRING:
            append(Data("mMSString", _decode_text(buf, start, end, "utf-8")))
        elif tag == TAG_BINARY_TIME:
            if end - start not in (4, 6):
                raise DecodeError("bad-binary-time", "binary-time is not 4 or 6 octets", pos)
            append(Data("binary-time", bytes(buf[start:end])))
        elif tag == TAG_BCD:
            append(Data("bcd", decode_unsigned(buf, start, end)))
        elif tag == TAG_BOOLEAN_ARRAY:
            append(Data("booleanArray", _decode_bits(buf, start, end)))
        elif tag == TAG_REAL:
            append(Data("real", _decode_real(buf, start, end)))
        elif tag == TAG_OBJ_ID:
            append(Data("objId", _decode_obj_id(buf, start, end)))
        elif tag == TAG_GENERALIZED_TIME:
            append(Data("generalized-time", _decode_text(buf, start, end, "ascii")))
        else:
            raise DecodeError("unknown-tag", f"unknown Data tag 0x{tag:02X}", pos)
        pos = end
    return tuple(out)
