"""The scapy GOOSE layer the bench measures: it really dissects our frames, every field."""

from __future__ import annotations

from dataclasses import replace

from scapy.layers.l2 import Ether

from ied.bench.codec import APPID, DST, SRC, bench_pdu
from ied.bench.scapy_goose import Goose, GoosePdu
from ied.data import BitString, Data, UtcTime
from ied.goose.pdu import encode_frame


def test_dissects_every_field_and_primitive_data_type() -> None:
    values = (Data("boolean", True), Data("bit-string", BitString("0110")),
              Data("integer", -5), Data("unsigned", 70000), Data("float32", 0.5),
              Data("octet-string", b"\x00\xa5"), Data("visible-string", "abc"),
              Data("utc-time", UtcTime(1_700_000_000, 1 << 23, 0x0A)))
    pdu = replace(bench_pdu(), st_num=70000, sq_num=3, all_data=values, simulation=True)
    packet = Ether(encode_frame(pdu, DST, SRC, APPID))
    header, apdu = packet[Goose], packet[GoosePdu]
    assert (header.appid, header.reserved1) == (APPID, 0x8000)
    assert apdu.gocbRef.val == pdu.gocb_ref.encode() and apdu.goID.val == b"R12_Trip"
    assert (apdu.stNum.val, apdu.sqNum.val, apdu.numDatSetEntries.val) == (70000, 3, 8)
    assert apdu.simulation.val and not apdu.ndsCom.val
    assert apdu.t.val == pdu.t.to_bytes()
    members = [entry.value for entry in apdu.allData]
    assert [type(m).__name__ for m in members] == [
        "DataBoolean", "DataBitString", "DataInteger", "DataUnsigned", "DataFloat",
        "DataOctetString", "DataVisibleString", "DataUtcTime"]
    assert members[2].value.val == -5 and members[3].value.val == 70000
    assert members[1].value.val == "0110"
    assert members[6].value.val == b"abc"
