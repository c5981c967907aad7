"""JSON shapes of decoded frames (what `ied decode` and `ied subscribe` print): one value
form per Data type, and output that strict JSON accepts for any frame."""

from __future__ import annotations

import json
import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ied.data import BitString, Data, UtcTime
from ied.goose.pdu import GoosePdu, decode_frame, encode_frame
from ied.render import data_json, goose_json, sv_json
from ied.sv.pdu import SvAsdu
from ied.sv.pdu import decode_frame as decode_sv
from ied.sv.pdu import encode_frame as encode_sv
from tests.strategies import data_values, goose_pdus, sv_asdus

DST = bytes.fromhex("010ccd010001")
SRC = bytes.fromhex("001a2b3c4d5e")


@pytest.mark.parametrize(("item", "value"), [
    (Data("boolean", True), True),
    (Data("integer", -5), -5),
    (Data("unsigned", 7), 7),
    (Data("bcd", 42), 42),
    (Data("float32", 1.5), 1.5),
    (Data("float64", -0.25), -0.25),
    (Data("real", math.nan), "NaN"),
    (Data("float32", math.inf), "Infinity"),
    (Data("real", -math.inf), "-Infinity"),
    (Data("bit-string", BitString("0100")), "0100"),
    (Data("booleanArray", BitString("1")), "1"),
    (Data("octet-string", b"\xde\xad"), "dead"),
    (Data("binary-time", bytes.fromhex("0036ee80")), "0036ee80"),
    (Data("visible-string", "ok"), "ok"),
    (Data("mMSString", "é"), "é"),
    (Data("generalized-time", "20200913122640Z"), "20200913122640Z"),
    (Data("objId", (1, 3, 1)), "1.3.1"),
    (Data("utc-time", UtcTime(1600000000, 0x400000, 0x0A)), "2020-09-13T12:26:40.250000Z"),
    (Data("structure", (Data("boolean", False),)), [{"type": "boolean", "value": False}]),
    (Data("array", ()), []),
])
def test_data_value_forms(item: Data, value: object) -> None:
    assert data_json(item) == {"type": item.type, "value": value}


def test_goose_shape() -> None:
    pdu = GoosePdu(gocb_ref="LD/LLN0$GO$gcb", time_allowed_to_live=2000, dat_set="LD/LLN0$ds",
                   t=UtcTime(1600000000, 0x800000, 0x0A), st_num=3, sq_num=9, conf_rev=1,
                   all_data=(Data("boolean", True),), go_id="gcb", nds_com=True)
    raw = encode_frame(pdu, DST, SRC, 0x1001, vlan_id=0, simulation_bit=True)
    out = goose_json(4, decode_frame(raw))
    assert out == {
        "frame": 4, "src": "00:1a:2b:3c:4d:5e", "dst": "01:0c:cd:01:00:01",
        "vlan_id": 0, "vlan_priority": 4, "appid": 0x1001, "length": len(raw) - 16 - 2,
        "reserved1": 0x8000, "reserved2": 0, "simulation_bit": True,
        "protocol": "goose", "gocbRef": "LD/LLN0$GO$gcb", "timeAllowedtoLive": 2000,
        "datSet": "LD/LLN0$ds", "goID": "gcb", "t": "2020-09-13T12:26:40.500000Z",
        "t_quality": 0x0A, "stNum": 3, "sqNum": 9, "simulation": False, "confRev": 1,
        "ndsCom": True, "numDatSetEntries": 1,
        "allData": [{"type": "boolean", "value": True}],
    }


def test_sv_shape() -> None:
    asdu = SvAsdu(sv_id="MU01", smp_cnt=12, conf_rev=1, smp_synch=2, samples=((-5, 0x2000),),
                  refr_tm=UtcTime(1600000000, 0, 0), gm_identity=bytes(range(8)))
    out = sv_json(None, decode_sv(encode_sv((asdu,), DST, SRC, 0x4000)))
    assert out["protocol"] == "sv" and out["noASDU"] == 1 and out["vlan_id"] is None
    assert out["asdus"] == [{
        "svID": "MU01", "datSet": None, "smpCnt": 12, "confRev": 1,
        "refrTm": "2020-09-13T12:26:40.000000Z", "smpSynch": 2, "smpRate": None,
        "smpMod": None, "gmIdentity": "0001020304050607",
        "samples": [{"value": -5, "quality": 0x2000}],
    }]


@given(st.one_of(data_values, st.sampled_from([
    Data("float64", math.nan), Data("float32", -math.inf), Data("real", math.inf)])))
def test_any_data_is_strict_json(item: Data) -> None:
    json.dumps(data_json(item), allow_nan=False)


@given(goose_pdus)
def test_any_goose_frame_is_strict_json(pdu: GoosePdu) -> None:
    json.dumps(goose_json(1, decode_frame(encode_frame(pdu, DST, SRC, 1))), allow_nan=False)


@given(st.lists(sv_asdus, min_size=1, max_size=3).map(tuple))
def test_any_sv_frame_is_strict_json(asdus: tuple[SvAsdu, ...]) -> None:
    json.dumps(sv_json(1, decode_sv(encode_sv(asdus, DST, SRC, 0x4000))), allow_nan=False)
