"""Typed MMS Data: every type's TLV written out by hand from the MMS Data CHOICE tags
(IEC 61850-8-1 / ISO 9506-2) and X.690 content rules, decode errors with their reasons, and
hypothesis round trips over recursive values."""

from __future__ import annotations

import math

import pytest
from hypothesis import given

from ied.ber import DecodeError
from ied.data import BitString, Data, UtcTime, decode_data_sequence, encode_data
from tests.strategies import data_values


def decode_one(raw: bytes) -> Data:
    (item,) = decode_data_sequence(raw, 0, len(raw))
    return item


U = UtcTime(0x5F5E1000, 0x400000, 0x0A)  # 2020-09-13T12:26:40.25Z, 10-bit accuracy

# (Data, TLV): the encoder must produce exactly these octets and the decoder must read them.
CANONICAL = [
    (Data("boolean", True), "8301ff"),
    (Data("boolean", False), "830100"),
    (Data("bit-string", BitString("")), "840100"),                # only the unused-bits octet
    (Data("bit-string", BitString("1")), "84020780"),             # 7 unused bits
    (Data("bit-string", BitString("101100110")), "840307b300"),   # 9 bits over two octets
    (Data("bit-string", BitString("00000000")), "84020000"),      # a whole octet, no padding
    (Data("integer", 0), "850100"),
    (Data("integer", -1), "8501ff"),
    (Data("integer", 1000), "850203e8"),
    (Data("integer", -128), "850180"),                            # one octet, not FF 80
    (Data("integer", -129), "8502ff7f"),
    (Data("unsigned", 0), "860100"),
    (Data("unsigned", 200), "860200c8"),                          # 0xC8 needs a leading zero
    (Data("float32", -0.5), "870508bf000000"),                    # exponent width 8, IEEE 754
    (Data("float64", 0.1), "87090b3fb999999999999a"),             # exponent width 11
    (Data("real", 0.0), "8800"),                                  # X.690 8.5.2: no content
    (Data("real", -0.0), "880143"),                               # 8.5.9 special values
    (Data("real", math.inf), "880140"),
    (Data("real", -math.inf), "880141"),
    (Data("real", 1.0), "8803800001"),                            # base 2: M=1, E=0
    (Data("real", -2.0), "8803c00101"),                           # sign bit, M=1, E=1
    (Data("real", 0.5), "880380ff01"),                            # E=-1
    (Data("real", 300.5), "880480ff0259"),                        # 601 * 2^-1
    (Data("real", 2.0**1000), "88048103e801"),                    # two exponent octets
    (Data("real", 5e-324), "880481fbce01"),                       # 2^-1074, a subnormal
    (Data("octet-string", b""), "8900"),
    (Data("octet-string", b"\x01\x02\x03"), "8903010203"),
    (Data("visible-string", "IED"), "8a03494544"),
    (Data("generalized-time", "20200913122640Z"), "8b0f" + b"20200913122640Z".hex()),
    (Data("binary-time", bytes.fromhex("0036ee80")), "8c040036ee80"),   # ms of day only
    (Data("binary-time", bytes.fromhex("0036ee800001")), "8c060036ee800001"),  # + days
    (Data("bcd", 1234), "8d0204d2"),
    (Data("booleanArray", BitString("0101")), "8e020450"),
    (Data("objId", (1, 2, 840, 10045)), "8f052a8648ce3d"),        # X.690 8.19 example arcs
    (Data("objId", (2, 999, 3)), "8f03883703"),                   # first octets 2*40+999
    (Data("mMSString", "€"), "9003e282ac"),                       # UTF-8
    (Data("utc-time", U), "91085f5e10004000000a"),
    (Data("structure", (Data("boolean", True), Data("integer", 5))), "a2068301ff850105"),
    (Data("array", ()), "a100"),
    (Data("array", (Data("array", (Data("unsigned", 1),)),)), "a105a103860101"),
]


@pytest.mark.parametrize(("item", "hex_"), CANONICAL, ids=[h for _, h in CANONICAL])
def test_canonical_encoding(item: Data, hex_: str) -> None:
    assert encode_data(item).hex() == hex_
    decoded = decode_one(bytes.fromhex(hex_))
    assert decoded == item
    if isinstance(item.value, float):  # -0.0 == 0.0: the sign must survive too
        assert math.copysign(1, decoded.value) == math.copysign(1, item.value)  # type: ignore[arg-type]


@pytest.mark.parametrize(("hex_", "expected"), [
    ("830101", Data("boolean", True)),                 # any non-zero octet is TRUE
    ("8503000005", Data("integer", 5)),                # padded
    ("8503fffffb", Data("integer", -5)),               # sign-extended
    ("860400000005", Data("unsigned", 5)),
    ("8d03000010", Data("bcd", 16)),
    ("8a8103494544", Data("visible-string", "IED")),   # non-minimal long-form length
    ("8103830101", Data("array", (Data("boolean", True),))),  # primitive-form array tag
    ("8203830100", Data("structure", (Data("boolean", False),))),
    ("8803900101", Data("real", 8.0)),                 # base 8: 1 * 8^1
    ("8803a40101", Data("real", 32.0)),                # base 16, scale 1: (1 << 1) * 16^1
    ("880483010203", Data("real", 12.0)),              # exponent length in its own octet
    ("880603312e354531", Data("real", 15.0)),          # decimal NR3 "1.5E1"
    ("880402322c35", Data("real", 2.5)),               # decimal comma
    ("880100", Data("real", 0.0)),                     # lone decimal-form octet, as Wireshark
])
def test_lenient_forms_decode(hex_: str, expected: Data) -> None:
    assert decode_one(bytes.fromhex(hex_)) == expected


def test_real_mantissa_wider_than_a_double_with_a_compensating_exponent() -> None:
    mantissa = (2**100).to_bytes(13, "big")  # 2^100 * 2^-100 = 1
    raw = bytes((0x88, 3 + len(mantissa), 0x81)) + (-100).to_bytes(2, "big", signed=True)
    assert decode_one(raw + mantissa) == Data("real", 1.0)


def test_real_overflow_is_infinite_not_an_error() -> None:
    assert decode_one(bytes.fromhex("880481700001")) == Data("real", math.inf)


def test_nan_round_trips() -> None:
    for kind, hex_ in (("real", "880142"), ("float32", "8705087fc00000")):
        decoded = decode_one(bytes.fromhex(hex_))
        assert decoded.type == kind
        assert math.isnan(decoded.value)  # type: ignore[arg-type]
        assert encode_data(decoded).hex() == hex_


def _nested_arrays(depth: int) -> bytes:
    raw = b""
    for _ in range(depth):
        raw = bytes((0xA1, len(raw))) + raw
    return raw


def test_nesting_limit() -> None:
    assert decode_data_sequence(_nested_arrays(16), 0, 32)
    with pytest.raises(DecodeError) as info:
        decode_data_sequence(_nested_arrays(17), 0, 34)
    assert info.value.reason == "too-deep"


@pytest.mark.parametrize(("hex_", "reason"), [
    ("8302ffff", "bad-boolean"),
    ("8300", "bad-boolean"),
    ("8400", "bad-bit-string"),                  # no unused-bits octet
    ("84020800", "bad-bit-string-padding"),      # 8 unused bits
    ("840103", "bad-bit-string-padding"),        # unused bits but no octets
    ("84020301", "bad-bit-string-padding"),      # unused bits set
    ("8e020701", "bad-bit-string-padding"),      # booleanArray has the same rules
    ("8500", "zero-length-integer"),
    ("8600", "zero-length-integer"),
    ("8d00", "zero-length-integer"),
    ("8601ff", "negative-unsigned"),
    ("870400000000", "bad-float"),               # no exponent-width octet
    ("87050900000000", "bad-float"),               # exponent width 9
    ("880144", "bad-real"),                      # unknown special value
    ("88024000", "bad-real"),                    # special value with extra octets
    ("88028001", "bad-real"),                    # no mantissa
    ("8803b00001", "bad-real"),                  # reserved base
    ("88020341", "bad-real"),                    # decimal form that does not parse
    ("880183", "bad-real"),                      # exponent length octet missing
    ("8a01c3", "bad-string"),                    # visible-string not ASCII
    ("9001ff", "bad-string"),                    # mMSString not UTF-8
    ("8c0500000000ff", "bad-binary-time"),
    ("8f00", "bad-obj-id"),
    ("8f0188", "bad-obj-id"),                    # ends inside an arc
    ("91070000000000000a", "bad-utc-time"),
    ("9200", "unknown-tag"),
    ("a300", "unknown-tag"),
    ("a1038301", "length-overrun"),              # member runs past its array
    ("a102830101", "length-overrun"),            # array length shorter than its member
])
def test_bad_data_has_a_reason(hex_: str, reason: str) -> None:
    with pytest.raises(DecodeError) as info:
        decode_data_sequence(bytes.fromhex(hex_), 0, len(hex_) // 2)
    assert info.value.reason == reason


@pytest.mark.parametrize("item", [
    Data("no-such-type", 1),
    Data("objId", (3, 1)),
    Data("objId", (1, 40)),
    Data("objId", (1,)),
    Data("unsigned", -1),
])
def test_unencodable_values_raise_value_error(item: Data) -> None:
    with pytest.raises(ValueError):
        encode_data(item)


@given(data_values)
def test_round_trip(item: Data) -> None:
    raw = encode_data(item)
    assert decode_data_sequence(raw, 0, len(raw)) == (item,)


def test_utc_time_from_timestamp_and_back() -> None:
    u = UtcTime.from_timestamp(1600000000.5)
    assert u == UtcTime(1600000000, 0x800000, 0x0A)
    assert u.timestamp() == 1600000000.5
    assert u.to_bytes().hex() == "5f5e10008000000a"
    assert UtcTime.from_bytes(u.to_bytes()) == u
    assert u.isoformat() == "2020-09-13T12:26:40.500000Z"


def test_utc_time_fraction_that_rounds_up_carries_into_seconds() -> None:
    assert UtcTime.from_timestamp(9.99999999999, quality=0) == UtcTime(10, 0, 0)


def test_bit_string_content_and_back() -> None:
    bits = BitString("1100000000001")
    assert bits.content().hex() == "03c008"
    assert BitString.from_content(3, bytes.fromhex("c008")) == bits
