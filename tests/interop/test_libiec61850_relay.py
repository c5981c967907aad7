"""A libiec61850 publisher stands in for R21, configured from R21's CID (gocbRef, datSet,
goID, APPID, MAC, VLAN, confRev and the five members of its status data set), while R12
and its six other neighbours run as `ied relay` daemons and a scripted grid stand-in feeds
an L12 fault. R12 trips by rule 1 on the third-party frames, over veth."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from ied.ethernet import mac_text
from ied.fleet.lab import Lab
from ied.runtime.child_output import LineReader, has_event
from ied.scl.extract import extract
from ied.scl.loader import load, loads
from ied.scl.writer import to_xml
from tests.commands.test_relay import CONFIG, Daemon, GridStandIn, wait_healthy, write_settings
from tests.relay.peers import SCD, wiring_of

pytestmark = [pytest.mark.interop, pytest.mark.netns]
pytest.importorskip("pyiec61850.pyiec61850", reason="pyiec61850-ng (libiec61850) not installed")

PEER = Path(__file__).resolve().parent / "peers" / "libiec61850_peer.py"
OURS = ("R12", "R23", "R24", "R25", "R32", "R42", "R52")
TIMEOUT = 30.0


def test_r12_trips_by_rule_1_on_a_libiec61850_r21(lab: Lab, tmp_path: Path) -> None:
    scd = load(SCD)
    cid = loads(to_xml(extract(scd, "R21")), "R21.cid")  # the peer's configuration: its CID
    r21 = wiring_of(cid, "R21").status
    wirings = {name: wiring_of(scd, name) for name in (*OURS, "R21")}
    pickups = write_settings(tmp_path / "settings.yaml")
    grid_host, peer_host = lab.add_host("grid"), lab.add_host("r21lib")
    hosts = {name: lab.add_host(name) for name in OURS}
    for name in OURS:
        for group in wirings[name].multicast_groups():
            lab.add_mdb(hosts[name], group)
        lab.add_mdb(grid_host, wirings[name].status.dst_mac)
    capture = lab.capture(tmp_path / "bridge.pcap")
    # R21, picked up from the start: the far end of L12 sees the fault R12 will see.
    peer = peer_host.popen(
        [sys.executable, str(PEER), "publish", "--iface", "eth0", "--gocbref", r21.gocb_ref,
         "--appid", hex(r21.appid), "--datset", r21.dat_set, "--goid", r21.go_id or "",
         "--dst", mac_text(r21.dst_mac), "--vlan-id", str(r21.vlan_id),
         "--vlan-priority", str(r21.vlan_priority), "--conf-rev", str(r21.conf_rev),
         "--tal", "1000", "--changes", "1", "--repeats", "100000", "--interval", "100",
         "--relay-status", "picked-up"],
        stdout=subprocess.PIPE, stderr=(tmp_path / "peer.log").open("wb"))
    try:
        LineReader(peer.stdout, "libiec61850 R21").expect(has_event("ready"), TIMEOUT)
        with GridStandIn(grid_host, wirings, tmp_path) as grid:
            daemons = {name: Daemon(hosts[name], name, tmp_path / "settings.yaml", CONFIG,
                                    tmp_path) for name in OURS}
            for daemon in daemons.values():
                daemon.wait_for(lambda r: r.get("event") == "relay running", "start-up")
            grid.pace()
            status = wait_healthy(daemons["R12"], lambda s: "R21" in s["neighbours_picked_up"],
                                  "R21 (libiec61850) heard, picked up")
            assert r21.gocb_ref not in status["stale_streams"]
            grid.fault({"R12": 3 * pickups["R12"]}, {"R12": {"R12"}})
            trip = daemons["R12"].wait_for(lambda r: r.get("decision") == "Trip", "a trip")
            rejected = _rejected(daemons["R12"].lines, r21.gocb_ref)
    finally:
        peer.terminate()
        peer.wait(timeout=10)
        stats = capture.stop()
    assert trip["rule"] == 1 and trip["neighbours"] == ["R21"], trip
    assert not rejected, rejected
    assert stats.captured > 0
    decoded = subprocess.run([sys.executable, "-m", "ied", "decode", "--json", "--strict",
                              "--scl", str(SCD), str(capture.path)],
                             capture_output=True, text=True, check=False)
    assert decoded.returncode == 0, decoded.stderr
    records = [json.loads(line) for line in decoded.stdout.splitlines()]
    frames = [r for r in records if r.get("gocbRef") == r21.gocb_ref]
    assert frames and all(r["scl"]["mismatch"] == [] for r in frames)
    assert frames[0]["allData"][0]["ref"] == "R21PROT/PTOC1.Str.general"


def _rejected(lines: list[dict[str, Any]], gocb_ref: str) -> list[dict[str, Any]]:
    return [r for r in lines if r.get("event") == "supervision" and r.get("stream") == gocb_ref
            and r.get("kind") in ("rejected", "stale")]
