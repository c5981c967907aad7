"""Sampled Values between the fleet and libiec61850 (through pyiec61850-ng), both ways, over
veth: libiec61850's SV subscriber receives a merging unit of `ied grid` with the values our
own decoder reads from the capture, and `ied relay` takes a libiec61850 SV publisher,
configured from the SCD, as its merging unit."""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

import pytest

from ied.ethernet import mac_text
from ied.fleet.lab import Lab
from ied.link.pcap import PcapReader
from ied.relay.status import query
from ied.render import decode_packet
from ied.runtime.child_output import LineReader, has_event
from ied.scl.loader import load
from tests.commands.test_relay import CONFIG, Daemon, write_settings
from tests.relay.peers import SCD, wiring_of

pytestmark = [pytest.mark.interop, pytest.mark.netns]
pytest.importorskip("pyiec61850.pyiec61850", reason="pyiec61850-ng (libiec61850) not installed")

PEER = Path(__file__).resolve().parent / "peers" / "libiec61850_sv_peer.py"
REPO = Path(__file__).resolve().parents[2]
TIMEOUT = 60.0
SAMPLES = 50


def test_libiec61850_receives_a_merging_unit_with_our_values(lab: Lab, tmp_path: Path) -> None:
    stream = wiring_of(load(SCD), "R12").measurement.stream
    grid_host, sub_host = lab.add_host("grid"), lab.add_host("svsub")
    lab.add_mdb(sub_host, stream.dst_mac)
    capture = lab.capture(tmp_path / "bridge.pcap")
    peer = sub_host.popen([sys.executable, str(PEER), "subscribe", "--iface", "eth0",
                           "--appid", hex(stream.appid), "--count", str(SAMPLES)],
                          stdout=subprocess.PIPE, stderr=(tmp_path / "peer.log").open("wb"))
    lines = LineReader(peer.stdout, "libiec61850 SV subscriber")
    lines.expect(has_event("ready"), TIMEOUT)
    scenario = tmp_path / "steady.yaml"
    scenario.write_text("name: steady\nduration_ms: 3000\n")
    grid = grid_host.popen([sys.executable, "-m", "ied", "grid", "--scl", str(SCD), "--iface",
                            "eth0", "--config", str(CONFIG), "--scenario", str(scenario),
                            "--rate", "1000", "--run-dir", str(tmp_path / "run")],
                           cwd=REPO, stdout=subprocess.DEVNULL,
                           stderr=(tmp_path / "grid.log").open("wb"))
    try:
        theirs = lines.records(SAMPLES, TIMEOUT, keep=lambda r: r.get("event") == "sample")
        assert peer.wait(timeout=TIMEOUT) == 0
    finally:
        grid.terminate()
        grid.wait(timeout=TIMEOUT)
        capture.stop()
    ours = {}
    with PcapReader(capture.path) as reader:
        for packet in reader:
            record = decode_packet(packet.index, *packet.l2())
            if record is None or record.get("protocol") != "sv":
                continue
            for asdu in record["asdus"]:
                if asdu["svID"] == stream.sv_id:
                    ours[asdu["smpCnt"]] = asdu
    assert len(theirs) == SAMPLES
    for sample in theirs:
        mine = ours[sample["smpCnt"]]
        assert sample["svID"] == stream.sv_id and sample["confRev"] == mine["confRev"]
        assert sample["smpRate"] == mine["smpRate"] == 1000
        assert sample["samples"] == [[s["value"], s["quality"]] for s in mine["samples"]]


def test_a_relay_takes_a_libiec61850_sv_publisher_as_its_merging_unit(
        lab: Lab, tmp_path: Path) -> None:
    wiring = wiring_of(load(SCD), "R12")
    stream, channel = wiring.measurement.stream, wiring.measurement.channel
    write_settings(tmp_path / "settings.yaml")
    pub_host, relay_host = lab.add_host("svpub"), lab.add_host("R12")
    for group in wiring.multicast_groups():
        lab.add_mdb(relay_host, group)
    milliamps = 123_456
    peer = pub_host.popen(
        [sys.executable, str(PEER), "publish", "--iface", "eth0", "--appid", hex(stream.appid),
         "--dst", mac_text(stream.dst_mac), "--sv-id", stream.sv_id,
         "--conf-rev", str(stream.conf_rev), "--vlan-id", str(stream.vlan_id),
         "--vlan-priority", str(stream.vlan_priority), "--smp-rate", "1000",
         "--channels", str(stream.num_channels), "--channel", str(channel),
         "--milliamps", str(milliamps)],
        stdout=subprocess.PIPE, stderr=(tmp_path / "peer.log").open("wb"))
    relay = None
    try:
        LineReader(peer.stdout, "libiec61850 SV publisher").expect(has_event("ready"), TIMEOUT)
        relay = Daemon(relay_host, "R12", tmp_path / "settings.yaml", CONFIG, tmp_path)
        relay.wait_for(lambda r: r.get("event") == "relay running", "start-up")
        deadline = time.monotonic() + TIMEOUT
        while True:
            status = query(relay.socket)
            sv = status["counters"]["sv"]
            accepted = sum(n for k, n in sv.items() if k.startswith("accepted:"))
            if accepted >= 200:
                break
            assert time.monotonic() < deadline, status
            time.sleep(0.1)
    finally:
        peer.terminate()
        peer.wait(timeout=TIMEOUT)
        if relay is not None:
            relay.proc.terminate()
            relay.proc.wait(timeout=TIMEOUT)
    assert status["current_a"] == pytest.approx(milliamps / 1000)
    assert stream.sv_id not in status["unheard_streams"]
    rejected = {k: n for k, n in sv.items() if k.startswith("rejected:")}
    assert not rejected, json.dumps(sv)
    assert status["state"] == "IDLE"
