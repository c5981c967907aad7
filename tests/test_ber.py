"""BER primitives: minimal encodings (X.690 8.1.3, 8.3.2), lenient decoding of padded
integers and long-form lengths, and the named reasons for bad TLVs."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ied.ber import (
    DecodeError,
    decode_signed,
    decode_unsigned,
    encode_length,
    encode_signed,
    encode_unsigned,
    read_header,
    tlv,
)


@pytest.mark.parametrize(("n", "expected"), [
    (0, "00"), (0x7F, "7f"), (0x80, "8180"), (0xFF, "81ff"), (0x100, "820100"),
    (0xFFFF, "82ffff"), (0x10000, "83010000"),
])
def test_length_short_and_long_form(n: int, expected: str) -> None:
    assert encode_length(n).hex() == expected


@pytest.mark.parametrize(("value", "expected"), [
    (0, "00"), (1, "01"), (127, "7f"), (128, "0080"), (255, "00ff"), (256, "0100"),
    (-1, "ff"), (-128, "80"), (-129, "ff7f"), (-256, "ff00"), (-32768, "8000"),
    (-32769, "ff7fff"), (2**31 - 1, "7fffffff"), (-(2**31), "80000000"),
])
def test_signed_integers_are_minimal(value: int, expected: str) -> None:
    """X.690 8.3.2: the first nine bits are never all zero or all one."""
    assert encode_signed(value).hex() == expected


@pytest.mark.parametrize(("value", "expected"), [
    (0, "00"), (127, "7f"), (128, "0080"), (2**32 - 1, "00ffffffff"), (2**31, "0080000000"),
])
def test_unsigned_integers_get_a_leading_zero_only_when_needed(value: int, expected: str) -> None:
    assert encode_unsigned(value).hex() == expected


def test_unsigned_refuses_negative() -> None:
    with pytest.raises(ValueError, match="negative"):
        encode_unsigned(-1)


def _minimal(octets: bytes) -> bool:
    return len(octets) == 1 or not (
        (octets[0] == 0x00 and not octets[1] & 0x80) or (octets[0] == 0xFF and octets[1] & 0x80)
    )


@given(st.integers(-(2**80), 2**80))
def test_signed_round_trip_minimal(value: int) -> None:
    raw = encode_signed(value)
    assert _minimal(raw)
    assert decode_signed(raw, 0, len(raw)) == value


@given(st.integers(0, 2**80))
def test_unsigned_round_trip_minimal(value: int) -> None:
    raw = encode_unsigned(value)
    assert _minimal(raw)
    assert decode_unsigned(raw, 0, len(raw)) == value


@given(st.integers(0, 2**40), st.integers(1, 6))
def test_padded_unsigned_is_accepted(value: int, pad: int) -> None:
    raw = b"\x00" * pad + encode_unsigned(value)
    assert decode_unsigned(raw, 0, len(raw)) == value


@given(st.integers(-(2**40), 2**40), st.integers(1, 6))
def test_sign_extended_signed_is_accepted(value: int, pad: int) -> None:
    raw = (b"\xff" if value < 0 else b"\x00") * pad + encode_signed(value)
    assert decode_signed(raw, 0, len(raw)) == value


@pytest.mark.parametrize("decode", [decode_signed, decode_unsigned])
def test_zero_length_integer(decode: object) -> None:
    with pytest.raises(DecodeError) as info:
        decode(b"\x85\x00", 2, 2)  # type: ignore[operator]
    assert info.value.reason == "zero-length-integer"
    assert info.value.offset == 2


def test_unsigned_with_sign_bit_is_negative() -> None:
    with pytest.raises(DecodeError) as info:
        decode_unsigned(b"\xff\xff\xff\xff", 0, 4)
    assert info.value.reason == "negative-unsigned"


@given(st.integers(0xA0, 0xBE).filter(lambda t: t & 0x1F != 0x1F), st.binary(max_size=300))
def test_tlv_round_trip(tag: int, content: bytes) -> None:
    raw = tlv(tag, content)
    assert read_header(raw, 0, len(raw)) == (tag, len(raw) - len(content), len(raw))


def test_non_minimal_long_form_length_is_accepted() -> None:
    raw = bytes.fromhex("8a820003") + b"abc"
    assert read_header(raw, 0, len(raw)) == (0x8A, 4, 7)


@pytest.mark.parametrize(("hex_", "reason", "offset"), [
    ("8a", "truncated", 0),                    # no length octet
    ("8a05616263", "length-overrun", 2),       # 5 content octets claimed, 3 present
    ("8a8201", "truncated", 1),                # long form cut inside its length octets
    ("8a80616263", "indefinite-length", 1),    # 0x80: indefinite form, not in GOOSE/SV
    ("8a850000000003616263", "bad-length", 1),  # a 5-octet length
    ("bf2001", "unknown-tag", 0),              # high-tag-number form
])
def test_bad_headers_have_a_reason(hex_: str, reason: str, offset: int) -> None:
    raw = bytes.fromhex(hex_)
    with pytest.raises(DecodeError) as info:
        read_header(raw, 0, len(raw))
    assert (info.value.reason, info.value.offset) == (reason, offset)


def test_header_must_end_within_its_container_not_the_buffer() -> None:
    raw = bytes.fromhex("8a03616263") + b"trailer"
    with pytest.raises(DecodeError) as info:
        read_header(raw, 0, 4)
    assert info.value.reason == "length-overrun"


def test_decode_error_shifted_keeps_reason_and_moves_offset() -> None:
    exc = DecodeError("truncated", "detail", 3)
    moved = exc.shifted(12)
    assert (moved.reason, moved.detail, moved.offset) == ("truncated", "detail", 15)
    assert str(moved) == "truncated at byte 15: detail"
    assert DecodeError("x").shifted(12).offset is None
