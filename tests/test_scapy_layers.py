"""The scapy GOOSE/SV layers: they dissect and rebuild the golden frames, agree with our codec
both ways on hypothesis-generated PDUs (two independent BER implementations), and drive a
structure-aware fuzz of our decoder through scapy's fuzz()."""

from __future__ import annotations

import random
from collections import Counter
from dataclasses import replace

from hypothesis import given, settings
from scapy.layers.l2 import Dot1Q, Ether
from scapy.packet import Padding, fuzz

from ied.ber import DecodeError
from ied.data import Data
from ied.goose.pdu import GoosePdu, decode_frame, encode_frame
from ied.goose.subscriber import GooseSubscriber
from ied.scapy_layers import (
    GOOSE,
    GOOSEPDU,
    SV,
    SVASDU,
    MMSData,
    SavPDU,
    from_scapy,
    random_members,
    to_scapy,
)
from ied.sv.pdu import decode_frame as decode_sv
from ied.sv.subscriber import SvSubscriber
from tests.golden import G1, G1_PDU, G2, G2_PDU, G3, S1, S1_ASDU, S2
from tests.strategies import data_values, goose_pdus

DST, SRC = G1[:6], G1[6:12]


def test_dissects_the_golden_goose_frames() -> None:
    p = Ether(G2)
    assert p[Dot1Q].vlan == 10 and p[Dot1Q].prio == 4
    h = p[GOOSE]
    assert (h.appid, h.length, h.simulation, h.reserved1, h.reserved2) == (0x1001, 176, 1, 0, 0)
    pdu = p[GOOSEPDU]
    assert pdu.gocbRef.val == b"SIM/LLN0$GO$all" and pdu.goID is None
    assert (pdu.stNum.val, pdu.sqNum.val, pdu.confRev.val) == (128, 2**32 - 1, 65536)
    assert pdu.t.val == G2_PDU.t.to_bytes()
    assert tuple(from_scapy(d) for d in pdu.allData) == G2_PDU.all_data
    assert bytes(p) == G2  # and builds them back


def test_trailer_is_padding_not_apdu() -> None:
    p = Ether(G3)
    assert p[Padding].load == bytes.fromhex("deadbeef0000")
    assert tuple(from_scapy(d) for d in p[GOOSEPDU].allData) == G1_PDU.all_data


def test_dissects_the_golden_sv_frames() -> None:
    p = Ether(S1)
    assert p[SV].appid == 0x4000 and p[SavPDU].noASDU.val == 1
    (asdu,) = p[SavPDU].seqASDU
    assert asdu.svID.val == b"MU01" and asdu.smpCnt.val == (3000).to_bytes(2, "big")
    assert asdu.sample.val == S1[-64:]
    assert bytes(p) == S1
    assert bytes(Ether(S2)) == S2


def test_a_frame_built_in_scapy_decodes_in_ours() -> None:
    pdu = G1_PDU
    frame = Ether(dst=DST, src=SRC) / GOOSE(appid=1) / GOOSEPDU(
        gocbRef=pdu.gocb_ref.encode(), timeAllowedtoLive=pdu.time_allowed_to_live,
        datSet=pdu.dat_set.encode(), goID=b"gcb", t=pdu.t.to_bytes(), stNum=1, sqNum=0,
        simulation=False, confRev=1, ndsCom=False, numDatSetEntries=3,
        allData=[to_scapy(d) for d in pdu.all_data])
    assert decode_frame(bytes(frame)).pdu == G1_PDU


def test_sv_built_in_scapy_decodes_in_ours() -> None:
    a = S1_ASDU
    frame = Ether(dst=S1[:6], src=S1[6:12]) / Dot1Q(prio=4, vlan=0) / SV(appid=0x4000) / SavPDU(
        noASDU=1, seqASDU=[SVASDU(svID=b"MU01", smpCnt=(3000).to_bytes(2, "big"),
                                  confRev=(1).to_bytes(4, "big"), smpSynch=b"\x02",
                                  sample=S1[-64:])])
    assert bytes(frame) == S1
    assert decode_sv(bytes(frame)).asdus == (a,)


@given(data_values)
def test_data_agrees_both_ways(item: Data) -> None:
    assert from_scapy(MMSData(bytes(to_scapy(item)))) == item


@settings(max_examples=50)  # scapy dissects slowly
@given(goose_pdus)
def test_our_frames_dissect_the_same_in_scapy(pdu: GoosePdu) -> None:
    p = Ether(encode_frame(pdu, DST, SRC, 0x1001, vlan_id=3))[GOOSEPDU]
    assert p.gocbRef.val == pdu.gocb_ref.encode()
    assert (p.stNum.val, p.sqNum.val, p.confRev.val, p.numDatSetEntries.val) == (
        pdu.st_num, pdu.sq_num, pdu.conf_rev, len(pdu.all_data))
    assert bool(p.simulation.val) == pdu.simulation and bool(p.ndsCom.val) == pdu.nds_com
    assert tuple(from_scapy(d) for d in p.allData) == pdu.all_data


@settings(max_examples=50)
@given(goose_pdus)
def test_scapy_frames_decode_the_same_in_ours(pdu: GoosePdu) -> None:
    frame = Ether(dst=DST, src=SRC) / GOOSE(appid=1) / GOOSEPDU(
        gocbRef=pdu.gocb_ref.encode(), timeAllowedtoLive=pdu.time_allowed_to_live,
        datSet=pdu.dat_set.encode(), goID=None if pdu.go_id is None else pdu.go_id.encode(),
        t=pdu.t.to_bytes(), stNum=pdu.st_num, sqNum=pdu.sq_num, simulation=pdu.simulation,
        confRev=pdu.conf_rev, ndsCom=pdu.nds_com, numDatSetEntries=len(pdu.all_data),
        allData=[to_scapy(d) for d in pdu.all_data], security=pdu.security)
    assert decode_frame(bytes(frame)).pdu == replace(pdu, num_dat_set_entries=len(pdu.all_data))


def _fuzzed_pdus(count: int) -> list[GOOSEPDU | SavPDU]:
    """Four kinds of scapy fuzz: everything random (t kept 8 octets, else every PDU stops
    there); only allData random, so decoding gets deep; and the same two for SV."""
    pdus: list[GOOSEPDU | SavPDU] = []
    for _ in range(count):
        pdus.append(fuzz(GOOSEPDU(t=bytes(8), allData=random_members())))
        members = random_members()
        pdus.append(GOOSEPDU(gocbRef=b"LD/LLN0$GO$g", timeAllowedtoLive=10, datSet=b"LD/ds",
                             t=bytes(8), stNum=1, sqNum=0, simulation=False, confRev=1,
                             ndsCom=False, numDatSetEntries=len(members), allData=members))
        pdus.append(SavPDU(noASDU=1, seqASDU=[fuzz(SVASDU())]))
        pdus.append(SavPDU(noASDU=1, seqASDU=[fuzz(SVASDU(
            svID=b"MU01", smpCnt=b"\x00\x01", confRev=bytes(4), smpSynch=b"\x02"))]))
    return pdus


def test_scapy_fuzz_reaches_only_decode_errors() -> None:
    """scapy's fuzz() randomises the ASN.1 fields (any integers, strings, Data alternatives,
    members); whatever our decoder makes of that, it raises only DecodeError and the
    subscribers raise nothing."""
    state = random.getstate()
    random.seed(61850)  # scapy draws its volatile values from the random module
    try:
        goose_subscriber, sv_subscriber = GooseSubscriber([]), SvSubscriber([])
        outcomes: Counter[str] = Counter()
        for pdu in _fuzzed_pdus(100):
            layer = GOOSE if isinstance(pdu, GOOSEPDU) else SV
            raw = bytes(Ether(dst=DST, src=SRC) / layer(appid=1) / pdu)
            decode = decode_frame if layer is GOOSE else decode_sv
            try:
                decode(raw)
                outcomes["decoded"] += 1
            except DecodeError as exc:
                outcomes[exc.reason] += 1
            goose_subscriber.receive(raw, 0.0)
            sv_subscriber.receive(raw, 0.0)
    finally:
        random.setstate(state)
    assert outcomes["decoded"] > 30      # the structured ones get through
    assert len(outcomes) > 4             # and the random ones reach several checks
