"""Sampled Values savPdu and frames (IEC 61850-9-2, 9-2LE): golden byte vectors written out by
hand, the strict checks with their reasons, and hypothesis round trips."""

from __future__ import annotations

from dataclasses import replace

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ied.ber import DecodeError
from ied.sv.pdu import SvAsdu, decode_frame, decode_pdu, encode_frame, encode_pdu
from tests.golden import S1, S1_ASDU, S2, S2_ASDUS
from tests.strategies import macs, sv_asdus


def test_golden_9_2le_frame() -> None:
    frame = decode_frame(S1)
    assert frame.asdus == (S1_ASDU,)
    assert frame.security is None
    h = frame.header
    assert (h.dst, h.src, h.vlan_id, h.vlan_priority, h.ethertype, h.appid, h.length) == (
        S1[:6], S1[6:12], 0, 4, 0x88BA, 0x4000, 102)
    assert encode_frame((S1_ASDU,), S1[:6], S1[6:12], 0x4000, vlan_id=0) == S1


def test_golden_frame_with_two_asdus_and_optional_fields() -> None:
    assert decode_frame(S2).asdus == S2_ASDUS
    assert encode_frame(S2_ASDUS, S2[:6], S2[6:12], 0x4001) == S2


def test_simulation_bit_and_trailer() -> None:
    frame = encode_frame((S1_ASDU,), S1[:6], S1[6:12], 0x4000, simulation_bit=True)
    decoded = decode_frame(frame + b"\x00" * 4)
    assert decoded.header.simulation_bit and decoded.header.reserved1 == 0x8000
    assert decoded.asdus == (S1_ASDU,)


def test_gm_identity_and_security() -> None:
    asdu = replace(S1_ASDU, gm_identity=bytes(range(8)))
    apdu = encode_pdu((asdu,), security=b"\x05\x00")
    assert apdu[5:9] == b"\x81\x02\x05\x00"
    assert decode_pdu(apdu, 0, len(apdu)) == ((asdu,), b"\x05\x00")
    constructed = apdu[:5] + b"\xa1" + apdu[6:]   # [1] ANY as the ASN.1 makes it
    assert decode_pdu(constructed, 0, len(apdu)) == ((asdu,), b"\x05\x00")


def test_encoder_refuses_what_9_2_forbids() -> None:
    with pytest.raises(ValueError, match="noASDU"):
        encode_pdu(())
    with pytest.raises(ValueError, match="gmIdentity"):
        encode_pdu((replace(S1_ASDU, gm_identity=b"\x00"),))


def _resized(frame: bytes, old: str, new: str) -> bytes:
    """Replace octets inside S1's ASDU and fix every enclosing length."""
    asdu = frame[35:].replace(bytes.fromhex(old), bytes.fromhex(new), 1)
    seq = b"\x30" + bytes((len(asdu),)) + asdu
    body = b"\x80\x01\x01\xa2" + bytes((len(seq),)) + seq
    apdu = b"\x60" + bytes((len(body),)) + body
    return frame[:20] + (len(apdu) + 8).to_bytes(2, "big") + frame[22:26] + apdu


BAD = [
    ("truncated", S1[:80], "truncated", 20),
    ("Length longer", S1[:20] + b"\x00\x67" + S1[22:], "truncated", 20),
    ("Length shorter", S1[:20] + b"\x00\x65" + S1[22:], "length-mismatch", 26),
    ("not a savPdu", S1[:26] + b"\x61" + S1[27:], "unknown-tag", 26),
    ("not SV", S1[:16] + b"\x88\xb8" + S1[18:], "not-sv", 16),
    ("noASDU 0", S1[:30] + b"\x00" + S1[31:], "bad-no-asdu", 28),
    ("noASDU 2, one ASDU", S1[:30] + b"\x02" + S1[31:], "entries-mismatch", 28),
    ("smpCnt of 1 octet", _resized(S1, "82020bb8", "820105"), "bad-field-size", 41),
    ("smpCnt of 3 octets", _resized(S1, "82020bb8", "8203000bb8"), "bad-field-size", 41),
    ("confRev of 1 octet", _resized(S1, "830400000001", "830101"), "bad-field-size", 45),
    ("smpSynch of 2 octets", _resized(S1, "850102", "85020002"), "bad-field-size", 51),
    ("sample not whole", _resized(S1, "8740000003e8", "873f0003e8"), "bad-sample", 56),
    ("missing smpCnt", _resized(S1, "82020bb8", ""), "missing-field", 35),
    ("fields out of order", _resized(S1, "82020bb8830400000001", "83040000000182020bb8"),
     "misplaced-tag", 47),
    ("unknown field", _resized(S1, "850102", "8a0102"), "unknown-tag", 51),
    ("svID not ASCII", _resized(S1, "4d553031", "4dd53031"), "bad-string", 37),
]


@pytest.mark.parametrize(("frame", "reason", "offset"), [b[1:] for b in BAD],
                         ids=[b[0] for b in BAD])
def test_strict_checks(frame: bytes, reason: str, offset: int) -> None:
    with pytest.raises(DecodeError) as info:
        decode_frame(frame)
    assert (info.value.reason, info.value.offset) == (reason, offset)


@pytest.mark.parametrize(("apdu_hex", "reason"), [
    ("6000", "missing-field"),                    # no noASDU
    ("6003800101", "missing-field"),              # no seqASDU
    ("6005800101a100", "missing-field"),          # security but no seqASDU
    ("6007800101a2023100", "unknown-tag"),        # an ASDU that is not a SEQUENCE
    ("6009800101a20230008300", "unknown-tag"),    # octets after seqASDU
    ("6005800101a200", "entries-mismatch"),       # noASDU 1, seqASDU empty
    ("6002" "8000", "zero-length-integer"),       # noASDU without content
])
def test_pdu_structure(apdu_hex: str, reason: str) -> None:
    apdu = bytes.fromhex(apdu_hex)
    with pytest.raises(DecodeError) as info:
        decode_pdu(apdu, 0, len(apdu))
    assert info.value.reason == reason


@given(st.lists(sv_asdus, min_size=1, max_size=4).map(tuple), macs, macs,
       st.integers(0, 0xFFFF), st.none() | st.integers(0, 0xFFF), st.booleans())
def test_round_trip(asdus: tuple[SvAsdu, ...], dst: bytes, src: bytes, appid: int,
                    vlan: int | None, sbit: bool) -> None:
    frame = decode_frame(encode_frame(asdus, dst, src, appid, vlan, 4, sbit))
    assert frame.asdus == asdus
    assert (frame.header.dst, frame.header.src, frame.header.appid, frame.header.vlan_id,
            frame.header.simulation_bit) == (dst, src, appid, vlan, sbit)
