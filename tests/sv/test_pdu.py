"""Sampled Values savPdu and frames (IEC 61850-9-2, 9-2LE): golden byte vectors written out by
hand, the strict checks with their reasons, and hypothesis round trips."""

from __future__ import annotations

from dataclasses import replace

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ied.ber import DecodeError
from ied.data import UtcTime
from ied.sv.pdu import SvAsdu, decode_frame, decode_pdu, encode_frame, encode_pdu
from tests.strategies import macs, sv_asdus


def hexbytes(*parts: str) -> bytes:
    return bytes.fromhex("".join(parts))


# Written from 9-2 / 9-2LE, not produced by our encoder; checked once with tshark 4.0.17
# (`tshark -r F -V`, and `-o sv.decode_data_as_phsmeas:TRUE -T json` for the values and
# qualities): every field decodes to the values expected here.

# S1: one 9-2LE ASDU, priority-tagged (VID 0), 8 channels of INT32 value + quality.
S1 = hexbytes(
    "010ccd040001", "001a2b3c4d5f",
    "8100", "8000",                               # 802.1Q: PCP 4, VID 0
    "88ba", "4000", "0066", "0000", "0000",       # APPID 0x4000, Length 102 = 8 + 94
    "605c",                                       # savPdu [APPLICATION 0], 92 octets
    "800101",                                     # noASDU 1
    "a257",                                       # seqASDU [2]
    "3055",                                       # ASDU (SEQUENCE), 85 octets
    "8004", b"MU01".hex(),                        # svID
    "82020bb8",                                   # smpCnt 3000 (2 octets, fixed)
    "830400000001",                               # confRev 1 (4 octets, fixed)
    "850102",                                     # smpSynch 2: global
    "8740",                                       # sample, 64 octets = 8 x (value, quality)
    "000003e8", "00000000",                       # IA 1000
    "fffffc18", "00000000",                       # IB -1000
    "00000000", "00000000",                       # IC 0
    "00000000", "00002000",                       # IN 0, derived
    "000186a0", "00000000",                       # VA 100000
    "fffe7960", "00000000",                       # VB -100000
    "00000000", "00000001",                       # VC 0, validity invalid
    "00000000", "00002000",                       # VN 0, derived
)
S1_ASDU = SvAsdu(
    sv_id="MU01", smp_cnt=3000, conf_rev=1, smp_synch=2,
    samples=((1000, 0), (-1000, 0), (0, 0), (0, 0x2000), (100000, 0), (-100000, 0), (0, 1),
             (0, 0x2000)),
)

# S2: untagged, noASDU 2, every optional ASDU field (datSet, refrTm, smpRate, smpMod).
_S2_ASDU = ("302f", "800141", "810144", "8202{cnt}", "830400000002",
            "8408", "5f5e1000", "000000", "0a",   # refrTm
            "850100", "86020050",                 # smpSynch none, smpRate 80
            "8708", "{value}", "00000000",        # one channel
            "88020000")                           # smpMod 0: samples per nominal period
S2 = hexbytes(
    "010ccd040002", "001a2b3c4d5f", "88ba",
    "4001", "0071", "0000", "0000",              # Length 113 = 8 + 105
    "6067", "800102", "a262",
    *(p.format(cnt="0000", value="0000000a") for p in _S2_ASDU),
    *(p.format(cnt="0001", value="0000000b") for p in _S2_ASDU),
)
_S2_BASE = SvAsdu(sv_id="A", smp_cnt=0, conf_rev=2, smp_synch=0, samples=((10, 0),),
                  dat_set="D", refr_tm=UtcTime(1600000000, 0, 0x0A), smp_rate=80, smp_mod=0)
S2_ASDUS = (_S2_BASE, replace(_S2_BASE, smp_cnt=1, samples=((11, 0),)))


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
