"""GOOSE between `ied` and libiec61850 (through pyiec61850-ng), both directions, over veth
between two lab namespaces. The peer runs as its own process (tests/interop/peers/); every
frame is counted on the bridge and compared field by field with what the peer reports."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from ied.fleet.lab import Host, Lab
from ied.goose.pdu import decode_frame
from ied.runtime.child_output import LineReader, has_event
from tests.interop.interop_support import (
    ALL_VALUES,
    TIMEOUT,
    finish,
    ied,
    iso_ms,
    libiec_ms,
    stop_after,
    values_with_ms,
)

pytestmark = [pytest.mark.interop, pytest.mark.netns]
pytest.importorskip("pyiec61850.pyiec61850", reason="pyiec61850-ng (libiec61850) not installed")

from ied.bench.libiec import LibiecParser, libiec_vlan_reading  # noqa: E402 - after the skip

PEER = Path(__file__).resolve().parent / "peers" / "libiec61850_peer.py"
GOCB = "IEDLD/LLN0$GO$gcbTrip"
DATSET = "IEDLD/LLN0$dsTrip"
GOID = "IEDTrip"
# Above 255 so libiec61850's VLAN bit-mask bug shows in the priority it reads.
VLAN_ID = 0x105


def _peer(host: Host, log: Path, *args: str) -> tuple[subprocess.Popen[bytes], LineReader]:
    proc = host.popen([sys.executable, str(PEER), *args, "--iface", "eth0"],
                      stdout=subprocess.PIPE, stderr=log.open("wb"))
    lines = LineReader(proc.stdout, f"libiec61850 peer ({args[0]})")
    lines.expect(has_event("ready"), TIMEOUT)
    return proc, lines


def test_ied_publish_reaches_libiec61850_subscriber(lab: Lab, tmp_path: Path) -> None:
    pub, sub = lab.add_host("pub"), lab.add_host("sub")
    capture = lab.capture(tmp_path / "bridge.pcap")
    _, peer = _peer(sub, tmp_path / "peer.log", "subscribe", "--gocbref", GOCB,
                    "--appid", "0x1000")

    out = finish(ied(pub, "publish", "--iface", "eth0", "--appid", "0x1000", "--gocbref", GOCB,
                     "--datset", DATSET, "--goid", GOID, "--vlan-id", str(VLAN_ID),
                     "--vlan-priority", "4", "--values", ALL_VALUES, "--vary", "--count", "4",
                     "--change-every", "25", "--min-time", "2", "--max-time", "8", "--json"),
                 "ied publish")
    sent = [json.loads(line) for line in out.splitlines()]
    assert len({f["stNum"] for f in sent}) == 4 and len(sent) > 4  # changes + retransmissions

    received = peer.records(len(sent), TIMEOUT, keep=lambda r: r.get("event") == "frame")
    wire = stop_after(capture, len(sent))
    assert len(wire) == len(sent), "the bridge saw a different number of frames than were sent"
    for ours, theirs, frame in zip(sent, received, wire, strict=True):
        assert theirs["valid"] and theirs["parseError"] == 0, theirs
        assert (theirs["stNum"], theirs["sqNum"]) == (ours["stNum"], ours["sqNum"])
        assert theirs["values"] == values_with_ms(ours["allData"])
        assert theirs["gocbRef"] == GOCB and theirs["datSet"] == DATSET
        assert theirs["goID"] == GOID and theirs["appid"] == 0x1000
        assert theirs["confRev"] == ours["confRev"]
        assert theirs["timeAllowedtoLive"] == ours["timeAllowedtoLive"]
        t = decode_frame(frame).pdu.t  # the exact 24-bit fraction, which the JSON rounds
        assert iso_ms(ours["t"]) == t.seconds * 1000 + t.fraction * 1000 // 2**24
        assert theirs["t_ms"] == libiec_ms(t)
        assert not theirs["test"] and not theirs["ndsCom"]

    # libiec61850's live receiver never sees the tag (the kernel strips it), so its own parser
    # reads the tagged frames from the bridge capture.
    with LibiecParser() as observer:
        for frame, ours in zip(wire, sent, strict=True):
            observer.parse(frame)
            view = observer.view()
            tci = int.from_bytes(frame[14:16], "big")
            assert (view.st_num, view.sq_num) == (ours["stNum"], ours["sqNum"])
            assert view.vlan_set and view.vlan_id == VLAN_ID == ours["vlan_id"]
            assert tci >> 13 == ours["vlan_priority"] == 4
            # Its known bug: priority from the wrong bits (1 here, not 4).
            assert (view.vlan_id, view.vlan_priority) == libiec_vlan_reading(tci)


def test_libiec61850_publisher_reaches_ied_subscribe(lab: Lab, tmp_path: Path) -> None:
    pub, sub = lab.add_host("pub"), lab.add_host("sub")
    capture = lab.capture(tmp_path / "bridge.pcap")
    changes, repeats = 3, 2
    count = changes * (1 + repeats)
    gocb = "PEERLD/LLN0$GO$gcbStatus"
    subscriber = ied(sub, "subscribe", "--iface", "eth0", "--gocbref", gocb, "--json",
                     "--count", str(count))
    LineReader(subscriber.stderr, "ied subscribe").expect(has_event("listening"), TIMEOUT)

    peer = pub.popen([sys.executable, str(PEER), "publish", "--iface", "eth0",
                      "--gocbref", gocb, "--appid", "0x1001", "--datset", "PEERLD/LLN0$ds",
                      "--goid", "peerStatus", "--vlan-id", str(VLAN_ID), "--vlan-priority", "5",
                      "--tal", "3000", "--changes", str(changes), "--repeats", str(repeats)],
                     stdout=subprocess.PIPE, stderr=(tmp_path / "peer.log").open("wb"))
    sent = LineReader(peer.stdout, "libiec61850 publisher").records(
        count, TIMEOUT, keep=lambda r: r.get("event") == "sent")
    records = [json.loads(line) for line in finish(subscriber, "ied subscribe").splitlines()]
    accepted = [r for r in records if r.get("event") == "accepted"]
    assert accepted == records, "ied subscribe rejected or flagged a libiec61850 frame"
    assert len(accepted) == count
    for theirs, ours in zip(sent, accepted, strict=True):
        assert (ours["stNum"], ours["sqNum"]) == (theirs["stNum"], theirs["sqNum"])
        assert values_with_ms(ours["allData"]) == theirs["values"]
        assert (ours["vlan_id"], ours["vlan_priority"]) == (VLAN_ID, 5)
        assert ours["appid"] == 0x1001 and ours["dst"] == "01:0c:cd:01:00:02"
        assert (ours["gocbRef"], ours["datSet"], ours["goID"]) == (
            gocb, "PEERLD/LLN0$ds", "peerStatus")
        assert ours["timeAllowedtoLive"] == 3000 and ours["confRev"] == 1
        assert ours["numDatSetEntries"] == len(theirs["values"])
        assert not ours["simulation"] and not ours["simulation_bit"]
    # t is the time of the last state change: constant within a state, newer with each.
    times = {}
    for ours in accepted:
        times.setdefault(ours["stNum"], set()).add(ours["t"])
    assert all(len(ts) == 1 for ts in times.values())
    ordered = [next(iter(times[st])) for st in sorted(times)]
    assert ordered == sorted(ordered)

    assert len(stop_after(capture, count)) == count
