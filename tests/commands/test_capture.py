"""`ied capture` on a live link: the GOOSE and SV frames another host sends reach the pcap as
they were on the wire (802.1Q tags kept), other EtherTypes do not, and tshark reads it."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from ied.fleet.lab import Lab
from ied.link.pcap import read_pcap
from ied.runtime.child_output import LineReader, has_event
from tests.golden import G1, G2, S1

REPO = Path(__file__).resolve().parents[2]
TIMEOUT = 60.0
OTHER = bytes.fromhex("ffffffffffff001a2b3c4d5e88b5") + bytes(46)  # local experimental type

pytestmark = pytest.mark.netns


def test_capture_writes_goose_and_sv_with_their_tags(lab: Lab, tmp_path: Path) -> None:
    sender, tap = lab.add_host("sender"), lab.add_host("tap")
    out = tmp_path / "lan.pcap"
    capture = tap.popen([sys.executable, "-m", "ied", "capture", "--iface", "eth0", "-w",
                         str(out), "--count", "3"], cwd=REPO, stdout=subprocess.DEVNULL,
                        stderr=subprocess.PIPE)
    LineReader(capture.stderr, "ied capture").expect(has_event("listening"), TIMEOUT)
    link = sender.socket()
    for frame in (G1, OTHER, G2, S1):  # untagged GOOSE, VLAN 10 GOOSE, priority-tagged SV
        link.send(frame)
    _, err = capture.communicate(timeout=TIMEOUT)
    assert capture.returncode == 0, err
    assert [p.data for p in read_pcap(out)] == [G1, G2, S1]
    tshark = shutil.which("tshark")
    if tshark is not None:
        fields = ("eth.type", "vlan.id", "vlan.etype")
        shown = subprocess.run([tshark, "-r", str(out), "-T", "fields",
                                *(arg for field in fields for arg in ("-e", field))],
                               capture_output=True, text=True, check=True)
        assert shown.stdout.splitlines() == ["0x88b8\t\t", "0x8100\t10\t0x88b8",
                                             "0x8100\t0\t0x88ba"]


def test_capture_refuses_a_file_it_cannot_write(lab: Lab, tmp_path: Path) -> None:
    host = lab.add_host("tap")
    done = host.popen([sys.executable, "-m", "ied", "capture", "--iface", "eth0", "-w",
                       str(tmp_path / "none" / "lan.pcap")], cwd=REPO,
                      stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    out, err = done.communicate(timeout=TIMEOUT)
    assert done.returncode == 2 and out == ""
    assert err.splitlines()[-1].startswith("ied capture: ") and "lan.pcap" in err
