"""Values by name: `ied decode --scl` on a third-party capture whose SCL is at hand, and the
naming rules on records of our own SCD."""

from __future__ import annotations

import json
import subprocess
import sys
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest

from ied.data import Data, UtcTime
from ied.goose.pdu import GoosePdu, encode_frame
from ied.goose.stream import GooseStreamConfig
from ied.render import decode_packet
from ied.scl.loader import load
from ied.scl.naming import DataSetNames, lines

from .conftest import INTEROP, MICROGRID_SCD, REPO

LIBIEC_PCAP = INTEROP / "pcap" / "libiec61850_sll_vlan0_goose.pcapng"
LIBIEC_CID = INTEROP / "scl" / "libiec61850_simpleIO_direct_control_goose.cid"
SV_PCAP = INTEROP / "pcap" / "sv_9-2_vlan1_normal.pcap"
SV_ICD = INTEROP / "scl" / "libiec61850_sv_9-2LE.icd"


def decode(capture: Path, scl: Path, *extra: str) -> subprocess.CompletedProcess[str]:
    if not capture.exists() or not scl.exists():
        pytest.skip(f"interop data not found under {INTEROP.resolve()}")
    return subprocess.run([sys.executable, "-m", "ied", "decode", str(capture), "--scl",
                           str(scl), *extra], cwd=REPO, capture_output=True, text=True,
                          timeout=120, check=False)


def test_libiec61850_capture_named_by_its_cid() -> None:
    """The capture holds two publishers; the CID describes one (gcbEvents). Its every value
    gets its FCDA reference and FC, and the frames' datSet and confRev, which differ from
    the CID's, are flagged; the other publisher is "scl": null."""
    done = decode(LIBIEC_PCAP, LIBIEC_CID, "--json")
    assert done.returncode == 0, done.stderr
    records = [json.loads(line) for line in done.stdout.splitlines()]
    events = [r for r in records if r["gocbRef"] == "simpleIOGenericIO/LLN0$GO$gcbEvents"]
    others = [r for r in records if r not in events]
    assert events and others
    assert all(r["scl"] is None for r in others)
    for r in events:
        assert r["scl"]["cb_ref"] == "simpleIOGenericIO/LLN0$GO$gcbEvents"
        assert all("ref" in e and e["fc"] == "ST" for e in r["allData"])
        assert [e["ref"] for e in r["allData"][:2]] == [
            "simpleIOGenericIO/GGIO1.SPCSO1.stVal", "simpleIOGenericIO/GGIO1.SPCSO1.q"]
        assert any(m.startswith("confRev 1, the SCL says 2") for m in r["scl"]["mismatch"])
        assert any(m.startswith("datSet ") for m in r["scl"]["mismatch"])
    text = decode(LIBIEC_PCAP, LIBIEC_CID).stdout
    assert "        simpleIOGenericIO/GGIO1.SPCSO1.stVal = " in text
    assert "        (not in the SCL)" in text


def test_a_stream_the_icd_does_not_describe_is_marked() -> None:
    done = decode(SV_PCAP, SV_ICD, "--json")
    assert done.returncode == 0, done.stderr
    first = json.loads(done.stdout.splitlines()[0])
    assert first["asdus"][0]["svID"] == "4001" and first["asdus"][0]["scl"] is None


def _record(pdu: GoosePdu, stream: GooseStreamConfig) -> dict[str, Any]:
    frame = encode_frame(pdu, dst=stream.dst_mac, src=bytes(6), appid=stream.appid,
                         vlan_id=stream.vlan_id, vlan_priority=stream.vlan_priority)
    record = decode_packet(1, frame[:6], frame[6:12], frame[12:])
    assert record is not None
    return record


@pytest.fixture(scope="module")
def names() -> DataSetNames:
    return DataSetNames.from_document(load(MICROGRID_SCD))


def test_our_status_goose_is_named_member_by_member(names: DataSetNames) -> None:
    stream = next(s for s in names.goose_streams if s.gocb_ref == "R12PROT/LLN0$GO$gcbStatus")
    record = names.name(_record(status_pdu(stream), stream))
    assert record["scl"]["mismatch"] == []
    assert [e["ref"] for e in record["allData"]] == [
        "R12PROT/PTOC1.Str.general", "R12PROT/PTOC1.Str.dirGeneral", "R12PROT/PTOC1.Op.general",
        "R12PROT/GGIO1.IntIn1.stVal", "R12PROT/LLN0.Health.stVal"]
    assert lines(record)[0] == "        R12PROT/PTOC1.Str.general = True"


def test_a_frame_that_disagrees_with_its_control_block_is_flagged(names: DataSetNames) -> None:
    stream = next(s for s in names.goose_streams if s.gocb_ref == "R12PROT/LLN0$GO$gcbStatus")
    pdu = status_pdu(stream)
    wrong = replace(pdu, conf_rev=7, all_data=pdu.all_data[:4])
    record = names.name(_record(wrong, stream))
    assert record["scl"]["mismatch"] == ["confRev 7, the SCL says 1",
                                         "4 entries, the SCL's data set has 5"]
    assert "        SCL: confRev 7, the SCL says 1" in lines(record)


def status_pdu(stream: GooseStreamConfig) -> GoosePdu:
    values = (Data("boolean", True), Data("integer", 1), Data("boolean", False),
              Data("integer", 2), Data("integer", 1))
    return GoosePdu(gocb_ref=stream.gocb_ref, time_allowed_to_live=50,
                    dat_set=stream.dat_set, t=UtcTime.from_timestamp(0.0), st_num=1,
                    sq_num=0, conf_rev=stream.conf_rev, all_data=values, go_id=stream.go_id)
