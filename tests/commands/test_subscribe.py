"""`ied subscribe --scl` on a live link: `ied publish` sends R12's status GOOSE as the SCD
describes it, and the subscriber, configured from the SCD, names every value."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from ied.ethernet import mac_text
from ied.fleet.lab import Lab
from ied.goose.stream import GooseStreamConfig
from ied.runtime.child_output import LineReader, has_event
from ied.scl.loader import load
from ied.scl.naming import DataSetNames

REPO = Path(__file__).resolve().parents[2]
SCD = REPO / "scl" / "microgrid.scd"
TIMEOUT = 60.0

pytestmark = pytest.mark.netns


def r12_status() -> GooseStreamConfig:
    return next(s for s in DataSetNames.from_document(load(SCD)).goose_streams
                if s.gocb_ref == "R12PROT/LLN0$GO$gcbStatus")


def publish_to_subscribe(lab: Lab, stream: GooseStreamConfig, publish: list[str],
                         subscribe: list[str]) -> list[dict[str, Any]]:
    """`ied publish` of one state change of `stream` to `ied subscribe --scl`, each with its
    extra options; the subscriber's JSON records. The lab's hosts are made on first use."""
    pub, sub = (lab.hosts.get(name) or lab.add_host(name) for name in ("pub", "sub"))
    subscriber = sub.popen([sys.executable, "-m", "ied", "subscribe", "--iface", "eth0",
                            "--scl", str(SCD), "--gocbref", stream.gocb_ref, "--json",
                            *subscribe], cwd=REPO, stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE)
    LineReader(subscriber.stderr, "ied subscribe").expect(has_event("listening"), TIMEOUT)
    publisher = pub.popen(
        [sys.executable, "-m", "ied", "publish", "--iface", "eth0",
         "--dst", mac_text(stream.dst_mac), "--appid", hex(stream.appid),
         "--gocbref", stream.gocb_ref, "--datset", stream.dat_set, "--goid", stream.go_id or "",
         "--conf-rev", str(stream.conf_rev), "--vlan-id", str(stream.vlan_id),
         "--values", "bool:true,int:1,bool:false,int:2,int:1", "--count", "1",
         "--max-time", "50", *publish],
        cwd=REPO, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        out, err = subscriber.communicate(timeout=TIMEOUT)
    finally:
        publisher.kill()
        publisher.wait()
    assert subscriber.returncode == 0, err
    return [json.loads(line) for line in out.decode().splitlines()]


def test_subscribe_names_the_values_of_a_stream_the_scd_describes(lab: Lab) -> None:
    stream = r12_status()
    printed = publish_to_subscribe(lab, stream, [], ["--count", "2"])
    # a busy host may add a stale and a recovered line between the two frames
    records = [r for r in printed if r["event"] in ("accepted", "rejected")]
    assert [r["event"] for r in records] == ["accepted", "accepted"], printed
    for record in records:
        assert record["scl"] == {"cb_ref": stream.gocb_ref, "dat_set": stream.dat_set,
                                 "conf_rev": stream.conf_rev, "mismatch": []}
        assert [(e["ref"], e["value"]) for e in record["allData"]] == [
            ("R12PROT/PTOC1.Str.general", True), ("R12PROT/PTOC1.Str.dirGeneral", 1),
            ("R12PROT/PTOC1.Op.general", False), ("R12PROT/GGIO1.IntIn1.stVal", 2),
            ("R12PROT/LLN0.Health.stVal", 1)]


def test_with_keys_subscribe_accepts_the_signed_stream_and_refuses_it_unsigned(
        lab: Lab, tmp_path: Path) -> None:
    """Both given the same key file: `ied publish --keys` signs, `ied subscribe --keys`
    accepts; the same publisher without a key file is refused frame by frame."""
    keys = tmp_path / "keys.yaml"
    subprocess.run([sys.executable, "-m", "ied", "keys", "generate", "--seed", "sub-test",
                    "-o", str(keys)], cwd=REPO, check=True, capture_output=True, timeout=60)
    stream = r12_status()
    signed = publish_to_subscribe(lab, stream, ["--keys", str(keys)],
                                  ["--keys", str(keys), "--count", "2"])
    events = [r["event"] for r in signed]  # a busy host may add stale and recovered
    assert events.count("accepted") == 2 and "rejected" not in events, signed
    plain = publish_to_subscribe(lab, stream, [], ["--keys", str(keys), "--duration", "5"])
    assert plain and all((r["event"], r["reason"]) == ("rejected", "auth-missing")
                         for r in plain), plain
