"""Decoded GOOSE and SV frames as JSON-ready dicts: the shapes `ied decode` and
`ied subscribe` print (documented in the README), and the fleet report reads. Field names
follow IEC 61850-8-1/9-2."""

from __future__ import annotations

from typing import Any

from ied.ber import DecodeError
from ied.data import BitString, Data, UtcTime
from ied.ethernet import Header, mac_text
from ied.goose import pdu as goose
from ied.goose.pdu import GooseFrame
from ied.goose.stream import GOOSE_ETHERTYPE
from ied.sv import pdu as sv
from ied.sv.pdu import SvFrame
from ied.sv.stream import SV_ETHERTYPE


def data_json(item: Data) -> dict[str, Any]:
    kind, value = item
    out: Any
    if kind in ("structure", "array"):
        out = [data_json(member) for member in value]  # type: ignore[union-attr]
    elif isinstance(value, BitString):
        out = value.bits
    elif isinstance(value, UtcTime):
        out = value.isoformat()
    elif isinstance(value, bytes):
        out = value.hex()
    elif kind == "objId":
        out = ".".join(str(arc) for arc in value)  # type: ignore[union-attr]
    else:
        out = value
    if isinstance(out, float) and out != out:
        out = "NaN"
    elif isinstance(out, float) and out in (float("inf"), float("-inf")):
        out = "Infinity" if out > 0 else "-Infinity"
    return {"type": kind, "value": out}


def header_json(frame_no: int | None, header: Header) -> dict[str, Any]:
    return {
        "frame": frame_no,
        "src": mac_text(header.src),
        "dst": mac_text(header.dst),
        "vlan_id": header.vlan_id,
        "vlan_priority": header.vlan_priority,
        "appid": header.appid,
        "length": header.length,
        "reserved1": header.reserved1,
        "reserved2": header.reserved2,
        "simulation_bit": header.simulation_bit,
    }


def goose_json(frame_no: int | None, frame: GooseFrame) -> dict[str, Any]:
    pdu = frame.pdu
    out = header_json(frame_no, frame.header)
    out.update({
        "protocol": "goose",
        "gocbRef": pdu.gocb_ref,
        "timeAllowedtoLive": pdu.time_allowed_to_live,
        "datSet": pdu.dat_set,
        "goID": pdu.go_id,
        "t": pdu.t.isoformat(),
        "t_quality": pdu.t.quality,
        "stNum": pdu.st_num,
        "sqNum": pdu.sq_num,
        "simulation": pdu.simulation,
        "confRev": pdu.conf_rev,
        "ndsCom": pdu.nds_com,
        "numDatSetEntries": pdu.num_dat_set_entries,
        "allData": [data_json(item) for item in pdu.all_data],
    })
    return out


def sv_json(frame_no: int | None, frame: SvFrame) -> dict[str, Any]:
    out = header_json(frame_no, frame.header)
    out.update({
        "protocol": "sv",
        "noASDU": len(frame.asdus),
        "asdus": [
            {
                "svID": a.sv_id,
                "datSet": a.dat_set,
                "smpCnt": a.smp_cnt,
                "confRev": a.conf_rev,
                "refrTm": a.refr_tm.isoformat() if a.refr_tm else None,
                "smpSynch": a.smp_synch,
                "smpRate": a.smp_rate,
                "smpMod": a.smp_mod,
                "gmIdentity": a.gm_identity.hex() if a.gm_identity else None,
                "samples": [{"value": v, "quality": q} for v, q in a.samples],
            }
            for a in frame.asdus
        ],
    })
    return out


def ethertype_of(rest: bytes) -> int | None:
    """The EtherType behind an optional 802.1Q tag."""
    offset = 4 if rest[:2] == b"\x81\x00" else 0
    if len(rest) < offset + 2:
        return None
    return int.from_bytes(rest[offset : offset + 2], "big")


def decode_packet(index: int, dst: bytes | None, src: bytes | None, rest: bytes
                  ) -> dict[str, Any] | None:
    """A captured frame's record: GOOSE or SV, `{"frame", "protocol", "error", "detail"}`
    when malformed, None for other protocols."""
    kind = ethertype_of(rest)
    try:
        if kind == GOOSE_ETHERTYPE:
            return goose_json(index, goose.decode_l2(dst, src, rest))
        if kind == SV_ETHERTYPE:
            return sv_json(index, sv.decode_l2(dst, src, rest))
    except DecodeError as exc:
        protocol = "goose" if kind == GOOSE_ETHERTYPE else "sv"
        return {"frame": index, "protocol": protocol, "error": exc.reason,
                "detail": str(exc)}
    return None
