"""The security extension: a golden signed GOOSE frame written out by hand, sign -> verify
round trips, and every way a tag can fail, each with its own reason."""

from __future__ import annotations

import hashlib
import hmac
import struct
from dataclasses import replace

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ied._accel import WHY_PYTHON, fast
from ied.goose import pdu as goose
from ied.security.extension import sign, verify
from ied.security.keys import Key, KeyRing
from ied.security.mac import HMAC_SHA256, HMAC_SHA256_128, MacAlgorithm
from ied.supervision import Reason
from ied.sv.pdu import decode_frame as decode_sv
from tests.golden import G1, G1_PDU, S1, hexbytes

KEY = Key(0x01020304, bytes(range(16)))
RING = KeyRing(HMAC_SHA256_128, {KEY.key_id: KEY})

# G1 signed with KEY: Reserved1 = 29 (the extension's length), the extension after the APDU.
G1_SIGNED_EXTENSION = hexbytes(
    "301b",                    # SEQUENCE, 27 octets
    "800401020304",            # [0] key id 0x01020304
    "810101",                  # [1] algorithm 1: HMAC-SHA256 truncated to 128 bits
    "8210", "2e37b710b940dc79e9ed976dec0ed813",  # [2] the 16-octet tag
)
G1_SIGNED = G1[:18] + b"\x00\x1d" + G1[20:] + G1_SIGNED_EXTENSION


def test_golden_signed_goose_frame() -> None:
    assert sign(G1, KEY, HMAC_SHA256_128) == G1_SIGNED
    covered = G1_SIGNED[14:len(G1)] + G1_SIGNED_EXTENSION[:-16]  # APPID .. the tag's header
    expected = hmac.new(KEY.secret, covered, hashlib.sha256).digest()[:16]
    assert G1_SIGNED_EXTENSION[-16:] == expected
    assert verify(G1_SIGNED, RING, 0.0) is None


def test_a_signed_frame_decodes_to_the_same_pdu() -> None:
    """Length still counts APPID..APDU: the codec sees the extension as a trailer."""
    assert goose.decode_frame(G1_SIGNED).pdu == G1_PDU
    assert goose.decode_pdu_reference(G1_SIGNED[12:], 10, len(G1) - 12) == G1_PDU


@pytest.mark.skipif(fast is None, reason=f"C against Python: {WHY_PYTHON}")
def test_c_and_python_decode_a_signed_frame_alike() -> None:
    dst, src, rest = G1_SIGNED[:6], G1_SIGNED[6:12], G1_SIGNED[12:]
    assert goose.decode_frame_fast(G1_SIGNED) == goose.decode_l2(dst, src, rest)


def _frame(st_num: int, sq_num: int, data: bytes, vlan_id: int | None) -> bytes:
    pdu = replace(G1_PDU, st_num=st_num, sq_num=sq_num,
                  all_data=(goose.Data("octet-string", data),))
    return goose.encode_frame(pdu, G1[:6], G1[6:12], 1, vlan_id=vlan_id)


@settings(max_examples=50, deadline=None)
@given(st.integers(1, 2**32 - 1), st.integers(0, 2**32 - 1), st.binary(max_size=200),
       st.one_of(st.none(), st.integers(0, 4095)), st.sampled_from([HMAC_SHA256_128, HMAC_SHA256]),
       st.binary(min_size=16, max_size=64), st.integers(0, 2**32 - 1))
def test_sign_verify_round_trip(st_num: int, sq_num: int, data: bytes, vlan_id: int | None,
                                algorithm: MacAlgorithm, secret: bytes, key_id: int) -> None:
    key = Key(key_id, secret)
    signed = sign(_frame(st_num, sq_num, data, vlan_id), key, algorithm)
    assert verify(signed, KeyRing(algorithm, {key_id: key}), 0.0) is None
    flipped = bytearray(signed)
    flipped[len(signed) // 2] ^= 0x01
    assert verify(bytes(flipped), KeyRing(algorithm, {key_id: key}), 0.0) is not None


def test_a_signed_sv_frame_verifies_and_decodes() -> None:
    signed = sign(S1, KEY, HMAC_SHA256_128)
    assert verify(signed, RING, 0.0) is None
    assert decode_sv(signed).asdus == decode_sv(S1).asdus


def _short_tag(octets: int) -> bytes:
    """G1_SIGNED with its tag cut to `octets`, every length announcing the cut consistently."""
    ext = (bytes((0x30, 11 + octets)) + G1_SIGNED_EXTENSION[2:12] + bytes((octets,))
           + G1_SIGNED_EXTENSION[13:13 + octets])
    return G1[:18] + struct.pack(">H", len(ext)) + G1[20:] + ext


def _tampered(at: int) -> bytes:
    out = bytearray(G1_SIGNED)
    out[at] ^= 0x40
    return bytes(out)


@pytest.mark.parametrize(("frame", "reason"), [
    (G1, Reason.AUTH_MISSING),
    (G1_SIGNED[:18] + b"\x00\x00" + G1_SIGNED[20:], Reason.AUTH_MISSING),  # length stripped
    (G1_SIGNED[:-1], Reason.AUTH_TRUNCATED),                           # tag cut short
    (G1_SIGNED[:len(G1) + 5], Reason.AUTH_TRUNCATED),                  # extension cut short
    (_short_tag(12), Reason.AUTH_TRUNCATED),                           # a 96-bit tag
    (_tampered(len(G1) + 10), Reason.AUTH_WRONG_ALGORITHM),            # algorithm 1 -> 0x41
    (_tampered(len(G1)), Reason.AUTH_MALFORMED),                       # not a SEQUENCE
    (_tampered(len(G1) + 4), Reason.AUTH_UNKNOWN_KEY),                 # key id 0x41020304
    (_tampered(40), Reason.AUTH_BAD_MAC),                              # gocbRef tampered
    (_tampered(len(G1_SIGNED) - 3), Reason.AUTH_BAD_MAC),              # tag tampered
    (_tampered(19), Reason.AUTH_TRUNCATED),                            # Reserved1 length +64
    (_tampered(18), Reason.AUTH_BAD_MAC),                              # a reserved bit set
], ids=lambda value: value if isinstance(value, str) else None)
def test_each_failure_has_its_reason(frame: bytes, reason: str) -> None:
    assert verify(frame, RING, 0.0) == reason


def test_forged_with_another_key_under_a_known_id() -> None:
    forged = sign(G1, Key(KEY.key_id, b"\xaa" * 16), HMAC_SHA256_128)
    assert verify(forged, RING, 0.0) == Reason.AUTH_BAD_MAC


def test_full_length_tag_against_a_truncated_tag_stream() -> None:
    assert verify(sign(G1, KEY, HMAC_SHA256), RING, 0.0) == Reason.AUTH_WRONG_ALGORITHM


def test_rotation_accepts_the_previous_key_until_it_expires() -> None:
    old = Key(1, b"\x01" * 16, valid_until=200.0)
    new = Key(2, b"\x02" * 16, valid_from=100.0)
    ring = KeyRing(HMAC_SHA256_128, {1: old, 2: new})
    assert ring.current(50.0) == old
    assert ring.current(150.0) == new
    signed_old = sign(G1, old, HMAC_SHA256_128)
    assert verify(signed_old, ring, 150.0) is None
    assert verify(signed_old, ring, 200.0) == Reason.AUTH_KEY_EXPIRED
    assert verify(sign(G1, new, HMAC_SHA256_128), ring, 50.0) == Reason.AUTH_KEY_EXPIRED


def test_sign_refuses_a_frame_with_a_trailer_or_already_signed() -> None:
    with pytest.raises(ValueError, match="unsigned"):
        sign(G1 + b"\x00" * 4, KEY, HMAC_SHA256_128)
    with pytest.raises(ValueError, match="unsigned"):
        sign(G1_SIGNED, KEY, HMAC_SHA256_128)


def test_sign_keeps_the_simulation_bit() -> None:
    simulated = G1[:18] + struct.pack(">H", 0x8000) + G1[20:]
    signed = sign(simulated, KEY, HMAC_SHA256_128)
    assert struct.unpack_from(">H", signed, 18)[0] == 0x8000 | 29
    assert verify(signed, RING, 0.0) is None
