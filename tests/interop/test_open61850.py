"""GOOSE between `ied` and open61850 (pure-Python, PyPI), both directions, over veth between
two lab namespaces: open61850's own capture, strict decoder and supervisor receive what
`ied publish` sends; frames from open61850's encoder reach `ied subscribe`."""

from __future__ import annotations

import json
import struct
import time
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import pytest

from ied.fleet.lab import Lab
from ied.link.netns import enter_netns
from ied.runtime.child_output import LineReader, has_event
from tests.interop.interop_support import ALL_VALUES, TIMEOUT, finish, ied, stop_after

pytestmark = [pytest.mark.interop, pytest.mark.netns]
o61850 = pytest.importorskip("open61850", reason="open61850 not installed")

from open61850 import data as odata  # noqa: E402 - after the skip
from open61850 import goose as ogoose  # noqa: E402
from open61850.capture import PacketCapture  # noqa: E402
from open61850.supervision import EventKind, GooseSupervisor  # noqa: E402

GOCB = "IEDLD/LLN0$GO$gcbTrip"


def _open61850_json(item: Any) -> dict[str, Any]:
    """An open61850 Data value in the shape of ied.render.data_json (utc-time as datetime)."""
    if isinstance(item, odata.BoolData):
        return {"type": "boolean", "value": item.value}
    if isinstance(item, odata.IntData):
        return {"type": "integer", "value": item.value}
    if isinstance(item, odata.UIntData):
        return {"type": "unsigned", "value": item.value}
    if isinstance(item, odata.FloatData):
        return {"type": "float64" if item.double else "float32", "value": item.value}
    if isinstance(item, odata.VisibleStringData):
        return {"type": "visible-string", "value": item.value}
    if isinstance(item, odata.OctetStringData):
        return {"type": "octet-string", "value": item.value.hex()}
    if isinstance(item, odata.BitStringData):
        bits = "".join(format(octet, "08b") for octet in item.value)
        return {"type": "bit-string", "value": bits[: len(bits) - item.unused_bits]}
    if isinstance(item, odata.TimestampData):
        return {"type": "utc-time", "value": item.value}
    if isinstance(item, odata.StructureData):
        return {"type": "structure", "value": [_open61850_json(m) for m in item.members]}
    if isinstance(item, odata.ArrayData):
        return {"type": "array", "value": [_open61850_json(e) for e in item.elements]}
    raise AssertionError(f"unexpected open61850 value {item!r}")


def _same_value(ours: dict[str, Any], theirs: dict[str, Any]) -> bool:
    """Equal Data, floats compared by their bits and times to the microsecond (our JSON
    truncates the 24-bit fraction, open61850 rounds it)."""
    if ours["type"] != theirs["type"]:
        return False
    kind, mine, other = ours["type"], ours["value"], theirs["value"]
    if kind in ("structure", "array"):
        return _same_data(mine, other)
    if kind in ("float32", "float64"):
        fmt = ">f" if kind == "float32" else ">d"
        return struct.pack(fmt, mine) == struct.pack(fmt, other)
    if kind == "utc-time":
        stamp = datetime.fromisoformat(mine.replace("Z", "+00:00"))
        return abs((stamp - other).total_seconds()) <= 1e-6
    return mine == other


def _same_data(ours: list[dict[str, Any]], theirs: list[dict[str, Any]]) -> bool:
    return len(ours) == len(theirs) and all(map(_same_value, ours, theirs))


def _receive(cap: PacketCapture, count: int) -> list[bytes]:
    frames: list[bytes] = []
    deadline = time.monotonic() + TIMEOUT
    while len(frames) < count and time.monotonic() < deadline:
        frame = cap.recv()  # returns None after the capture's own 50 ms timeout
        if frame is not None:
            frames.append(frame.data)
    return frames


@pytest.mark.parametrize(("tagged", "simulation"), [(True, False), (False, True)],
                         ids=["vlan", "untagged-simulation"])
def test_ied_publish_reaches_open61850(lab: Lab, tmp_path: Path, tagged: bool,
                                        simulation: bool) -> None:
    pub, sub = lab.add_host("pub"), lab.add_host("sub")
    capture = lab.capture(tmp_path / "bridge.pcap")
    with enter_netns(sub.netns):
        cap = PacketCapture(sub.iface, low_latency=True, outgoing=False)
    args = ["--vlan-id", "7", "--vlan-priority", "6"] if tagged else []
    args += ["--simulation"] if simulation else []
    try:
        publisher = ied(pub, "publish", "--iface", "eth0", "--gocbref", GOCB, "--goid", "trip",
                        "--values", ALL_VALUES, "--vary", "--count", "3", "--change-every", "25",
                        "--min-time", "2", "--max-time", "8", "--json", *args)
        sent = [json.loads(line) for line in finish(publisher, "ied publish").splitlines()]
        frames = _receive(cap, len(sent))
    finally:
        cap.close()
    assert len(frames) == len(sent), f"open61850 captured {len(frames)} of {len(sent)} frames"

    supervisor = GooseSupervisor()
    kinds: list[EventKind] = []
    for raw, ours in zip(frames, sent, strict=True):
        decoded = ogoose.decode_goose_frame(raw, strict=True)
        assert decoded is not None
        eth, pdu = decoded
        assert (eth.dst_mac, eth.src_mac, eth.app_id) == (ours["dst"], ours["src"], ours["appid"])
        assert (eth.vlan_id, eth.vlan_priority) == (ours["vlan_id"], ours["vlan_priority"])
        assert (eth.reserved1, eth.reserved2) == (ours["reserved1"], ours["reserved2"])
        assert (pdu.gocb_ref, pdu.dat_set, pdu.go_id) == (ours["gocbRef"], ours["datSet"],
                                                          ours["goID"])
        assert (pdu.st_num, pdu.sq_num) == (ours["stNum"], ours["sqNum"])
        assert pdu.time_allowed_to_live == ours["timeAllowedtoLive"]
        assert (pdu.conf_rev, pdu.num_dat_set_entries) == (ours["confRev"],
                                                           ours["numDatSetEntries"])
        assert (pdu.simulation, pdu.nds_com) == (ours["simulation"], ours["ndsCom"]) == (
            simulation, False)
        assert pdu.time_quality == ours["t_quality"]
        assert _same_value({"type": "utc-time", "value": ours["t"]},
                           {"type": "utc-time", "value": pdu.timestamp})
        theirs = [_open61850_json(item) for item in pdu.all_data]
        assert _same_data(ours["allData"], theirs), (ours["allData"], theirs)
        kinds += [event.kind for event in supervisor.feed(pdu, time.time(), eth)]
    expected = {EventKind.NEW_STREAM, EventKind.STATE_CHANGE}
    assert set(kinds) == expected | ({EventKind.SIMULATION} if simulation else set())
    assert kinds.count(EventKind.STATE_CHANGE) == 2
    assert supervisor.streams[GOCB].missed == 0

    assert len(stop_after(capture, len(sent))) == len(sent)


def _open61850_frames(src: str) -> list[bytes]:
    """Three states of three messages each, every Data type open61850 and IEC 61850 agree on
    (open61850 tags mMSString [15], the objId tag; IEC 61850-8-1 has [16], so it is left out)."""
    frames = []
    for state in range(3):
        t = datetime(2026, 1, 2, 3, 4, 5, 250_000 * state, tzinfo=UTC)
        values = [
            odata.BoolData(state % 2 == 1), odata.IntData(-70000 - state),
            odata.UIntData(4_000_000_000 + state), odata.FloatData(0.25 * state),
            odata.FloatData(-1.5e-300 * (state + 1), double=True),
            odata.VisibleStringData(f"state {state}"), odata.OctetStringData(bytes([state] * 5)),
            odata.BitStringData(bytes([0b1010_0000 | state << 3]), unused_bits=3),
            odata.TimestampData(t, quality=0x0A),
            odata.StructureData([odata.BoolData(True), odata.ArrayData(
                [odata.IntData(i) for i in range(state + 1)])]),
        ]
        for sq in range(3):
            pdu = ogoose.GoosePDU(
                gocb_ref="O61850LD/LLN0$GO$gcb", time_allowed_to_live=2000 + sq,
                dat_set="O61850LD/LLN0$ds", go_id="o61850", timestamp=t, st_num=state + 1,
                sq_num=sq, simulation=False, conf_rev=3, nds_com=False,
                num_dat_set_entries=len(values), all_data=values, time_quality=0x0A)
            frames.append(ogoose.encode_goose_frame(
                pdu, dst_mac="01:0c:cd:01:00:33", src_mac=src, app_id=0x0033, vlan_id=12,
                vlan_priority=5))
    return frames


def test_open61850_frames_reach_ied_subscribe(lab: Lab, tmp_path: Path) -> None:
    pub, sub = lab.add_host("pub"), lab.add_host("sub")
    capture = lab.capture(tmp_path / "bridge.pcap")
    link = pub.socket()
    frames = _open61850_frames(link.mac.hex(":"))
    subscriber = ied(sub, "subscribe", "--iface", "eth0", "--json", "--count", str(len(frames)))
    LineReader(subscriber.stderr, "ied subscribe").expect(has_event("listening"), TIMEOUT)
    for frame in frames:
        link.send(frame)
    records = [json.loads(line) for line in finish(subscriber, "ied subscribe").splitlines()]

    assert [r["event"] for r in records] == ["accepted"] * len(frames)
    for frame, ours in zip(frames, records, strict=True):
        eth, pdu = ogoose.decode_goose_frame(frame)
        assert (ours["dst"], ours["src"], ours["appid"]) == (eth.dst_mac, eth.src_mac, eth.app_id)
        assert (ours["vlan_id"], ours["vlan_priority"]) == (12, 5)
        assert (ours["stNum"], ours["sqNum"]) == (pdu.st_num, pdu.sq_num)
        assert (ours["gocbRef"], ours["datSet"], ours["goID"]) == (pdu.gocb_ref, pdu.dat_set,
                                                                    pdu.go_id)
        assert (ours["timeAllowedtoLive"], ours["confRev"]) == (pdu.time_allowed_to_live, 3)
        assert ours["t_quality"] == 0x0A
        assert _same_value({"type": "utc-time", "value": ours["t"]},
                           {"type": "utc-time", "value": pdu.timestamp})
        theirs = [_open61850_json(item) for item in pdu.all_data]
        assert _same_data(ours["allData"], theirs), (ours["allData"], theirs)
        assert ours["numDatSetEntries"] == len(theirs)

    assert stop_after(capture, len(frames)) == frames
