from __future__ import annotations

import json
import subprocess
import sys
import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest
import yaml

from ied.commands import scl as scl_command
from ied.config_paths import SCHEMA
from ied.scl.loader import load
from tests.scl.conftest import MICROGRID_SCD, MICROGRID_YAML, REPO, CliResult, interop_files

Run = Callable[..., CliResult]
S = "{http://www.iec.ch/61850/2003/SCL}"


# tExtRef of the 2007B4 schema (SCL_IED.xsd), with desc from agDesc.
EXTREF_SCHEMA = {"desc", "iedName", "ldInst", "prefix", "lnClass", "lnInst", "doName", "daName",
                 "intAddr", "serviceType", "srcLDInst", "srcPrefix", "srcLNClass", "srcLNInst",
                 "srcCBName", "pServT", "pLN", "pDO", "pDA"}


def bare(attrib: dict[str, str]) -> dict[str, str]:
    return {k: v for k, v in attrib.items() if not k.startswith("{")}


def key(d: dict[str, str]) -> str:
    return repr(sorted(d.items()))


def expected_from_xml(path: Path) -> dict[str, Any]:
    """The file's control blocks, addresses and ExtRefs, read with xml.etree."""
    root = ET.parse(path).getroot()
    addresses: dict[tuple[str, str, str, str], dict[str, Any]] = {}
    for cap in root.iter(f"{S}ConnectedAP"):
        for kind in ("GSE", "SMV"):
            for cb in cap.findall(f"{S}{kind}"):
                ps = {p.get("type"): (p.text or "").strip()
                      for p in cb.findall(f"{S}Address/{S}P")}
                addresses[(kind, cap.get("iedName"), cb.get("ldInst"), cb.get("cbName"))] = {  # type: ignore[index]
                    "mac": ps["MAC-Address"].upper() if "MAC-Address" in ps else None,
                    "appid": int(ps["APPID"], 16) if "APPID" in ps else None,
                    "vlan_id": int(ps["VLAN-ID"], 16) if "VLAN-ID" in ps else None,
                    "vlan_priority": int(ps["VLAN-PRIORITY"]) if "VLAN-PRIORITY" in ps else None,
                }
    ieds: dict[str, Any] = {}
    for ied in root.findall(f"{S}IED"):
        name = ied.get("name")
        blocks: dict[str, dict[str, Any]] = {}
        for ld in ied.iter(f"{S}LDevice"):
            ln0 = ld.find(f"{S}LN0")
            sets = {ds.get("name"): ds for ds in ln0.findall(f"{S}DataSet")}  # type: ignore[union-attr]
            for tag, kind, fc in (("GSEControl", "GSE", "GO"),
                                  ("SampledValueControl", "SMV", "MS")):
                for cb in ln0.findall(f"{S}{tag}"):  # type: ignore[union-attr]
                    ds = cb.get("datSet")
                    blocks[f"{name}{ld.get('inst')}/LLN0${fc}${cb.get('name')}"] = {
                        "id": cb.get("appID") or cb.get("smvID"),
                        "conf_rev": int(cb.get("confRev")) if cb.get("confRev") else None,
                        "dat_set": f"{name}{ld.get('inst')}/LLN0${ds}" if ds else None,
                        "members": len(sets[ds].findall(f"{S}FCDA")) if ds else 0,
                        "address": addresses.get((kind, name, ld.get("inst"),  # type: ignore[arg-type]
                                                  cb.get("name"))),
                        "fcdas": [bare(f.attrib) for f in sets[ds].findall(f"{S}FCDA")]
                        if ds else [],
                    }
        ext_refs = [{k: v for k, v in x.attrib.items() if k in EXTREF_SCHEMA}
                    for x in ied.iter(f"{S}ExtRef")]
        ieds[name] = {"blocks": blocks, "ext_refs": ext_refs}  # type: ignore[index]
    return ieds


def entry_in(fcdas: list[dict[str, str]], ext: dict[str, str]) -> int:
    """Index of the FCDA that carries the ExtRef's value (same or enclosing data)."""
    for i, f in enumerate(fcdas):
        same_ln = all(f.get(k, "") == ext.get(k, "") for k in ("ldInst", "prefix", "lnClass")) \
            and f.get("lnInst", "") == ext.get("lnInst", "")
        da, want = f.get("daName"), ext.get("daName")
        if same_ln and f.get("doName") == ext.get("doName") and (
                da is None or da == want or (want or "").startswith(f"{da}.")):
            return i
    raise AssertionError(f"{ext} in no FCDA")


FIXTURES = REPO / "tests" / "scl" / "fixtures"
SDO_ARRAY = FIXTURES / "sdo-array-fcda.scd"        # daName="phsAHar(3).cVal", SISCO's shape
SED = FIXTURES / "sed-external-extref.scd"         # ExtRefs to IEDs outside the file


@pytest.mark.parametrize("path", [*interop_files(), SDO_ARRAY, SED], ids=lambda p: p.name)
def test_inspect_reports_what_the_file_says(run_cli: Run, path: Path) -> None:
    result = run_cli("inspect", path, "--json")
    assert result.code == 0, result.err
    report = json.loads(result.out)
    expected = expected_from_xml(path)
    assert [i["name"] for i in report["ieds"]] == list(expected)
    blocks_by_ref = {b: v for e in expected.values() for b, v in e["blocks"].items()}
    for got in report["ieds"]:
        want = expected[got["name"]]
        blocks = {b["cb_ref"]: b for b in (*got["goose"], *got["sv"])}
        assert set(blocks) == set(want["blocks"])
        for ref, w in want["blocks"].items():
            b = blocks[ref]
            assert (b.get("go_id") or b.get("sv_id"), b["conf_rev"], b["dat_set"],
                    len(b["members"]), b["address"]) == (
                w["id"], w["conf_rev"], w["dat_set"], w["members"], w["address"]), ref
            if b["stream"] is not None:
                assert (b["stream"]["dst_mac"], b["stream"]["appid"]) == (
                    w["address"]["mac"], w["address"]["appid"])
        got_refs = [s["ext_ref"] for s in got["subscriptions"]] + \
                   [u["ext_ref"] for u in got["unbound"]]
        assert sorted(got_refs, key=key) == sorted(want["ext_refs"], key=key)
        for sub in got["subscriptions"]:
            ext = sub["ext_ref"]
            if "srcCBName" in ext:
                kind = "GO" if ext.get("serviceType", "GOOSE") == "GOOSE" else "MS"
                ld = ext.get("srcLDInst", ext["ldInst"])
                assert sub["cb_ref"] == f"{ext['iedName']}{ld}/LLN0${kind}${ext['srcCBName']}"
            block = blocks_by_ref[sub["cb_ref"]]
            assert sub["positions"][0]["entry"] == entry_in(block["fcdas"], ext)


def test_an_fcda_may_address_an_sdo_array_element(run_cli: Run, xsd_dir: Path) -> None:
    assert run_cli("validate", SDO_ARRAY, "--xsd", xsd_dir).code == 0
    result = run_cli("inspect", SDO_ARRAY, "--json")
    assert result.code == 0, result.err
    (ied,) = json.loads(result.out)["ieds"]
    (block,) = ied["goose"]
    assert block["issues"] == [] and block["stream"]["num_entries"] == 2
    value, quality = block["members"]
    assert value["ref"] == "PQMMEAS/MHAI1.HA.phsAHar(3).cVal"
    assert value["type"]["type_id"] == "Vector_T"
    assert value["type"]["children"][0]["children"][0]["b_type"] == "FLOAT32"
    assert quality["type"]["b_type"] == "Quality"
    assert block["stream"]["member_types"] == ["structure", "bit-string"]


def test_an_sed_names_ieds_elsewhere_unbound_and_warned(run_cli: Run, xsd_dir: Path) -> None:
    result = run_cli("inspect", SED, "--json")
    assert result.code == 0, result.err
    (ied,) = json.loads(result.out)["ieds"]
    (unbound,) = ied["unbound"]
    assert unbound["reason"] == "IED 'OTHERVENDOR_IED' is not in this file"
    assert unbound["line"] == 13
    checked = run_cli("validate", SED, "--xsd", xsd_dir, "--json")
    assert checked.code == 0, checked.out
    (finding,) = json.loads(checked.out)["findings"]
    assert (finding["severity"], finding["check"], finding["line"]) == (
        "warning", "outside-reference", 13)


def test_inspect_microgrid_r12(run_cli: Run) -> None:
    result = run_cli("inspect", MICROGRID_SCD, "--ied", "R12", "--json")
    assert result.code == 0, result.err
    (r12,) = json.loads(result.out)["ieds"]
    assert r12["goose"][0]["stream"]["gocb_ref"] == "R12PROT/LLN0$GO$gcbStatus"
    roles = [(s["role"], s["publisher"]) for s in r12["subscriptions"]
             if s["role"] not in ("grid_condition", "measurement")]
    assert roles == [("opposite_adjacent", "R21"), ("downstream_same", "R23"),
                     ("downstream_same", "R24"), ("downstream_same", "R25"),
                     ("downstream_opposite", "R32"), ("downstream_opposite", "R42"),
                     ("downstream_opposite", "R52")]
    measurement = [s for s in r12["subscriptions"] if s["role"] == "measurement"]
    assert [s["channel"] for s in measurement] == [0, 0]
    text = run_cli("inspect", MICROGRID_SCD, "--ied", "R12")
    assert "publishes GOOSE R12PROT/LLN0$GO$gcbStatus -> 01-0C-CD-01-00-01" in text.out


def test_validate_exit_codes(run_cli: Run, xsd_dir: Path, scl_dir: Path) -> None:
    ok = run_cli("validate", MICROGRID_SCD, "--xsd", xsd_dir)
    assert (ok.code, ok.out.strip()) == (0, f"{MICROGRID_SCD}: schema and semantic checks: "
                                            "0 errors, 0 warnings")
    bad = run_cli("validate", scl_dir / "libiec61850_simpleIO_direct_control_goose.cid",
                  "--json")
    assert bad.code == 1
    report = json.loads(bad.out)
    assert report["errors"] == len([f for f in report["findings"] if f["severity"] == "error"])
    assert {"schema", "duplicate-appid", "duplicate-mac"} <= {f["check"]
                                                              for f in report["findings"]}


def test_validate_without_schema_folder(run_cli: Run, monkeypatch: pytest.MonkeyPatch,
                                        tmp_path: Path) -> None:
    monkeypatch.delenv("IED_SCHEMA_DIR", raising=False)
    monkeypatch.setattr(scl_command, "SCHEMA", replace(SCHEMA, in_checkout=tmp_path / "none"))
    result = run_cli("validate", MICROGRID_SCD)
    assert result.code == 0
    assert "schema validation skipped" in result.err
    assert f"{tmp_path / 'none'} holds no SCL.xsd" in result.err  # what was searched
    assert result.out.strip().endswith("semantic checks: 0 errors, 0 warnings")
    missing = run_cli("validate", MICROGRID_SCD, "--xsd", tmp_path)
    assert missing.code == 2 and "no SCL.xsd" in missing.err


def test_generate_and_extract(run_cli: Run, tmp_path: Path, xsd_dir: Path) -> None:
    scd = tmp_path / "m.scd"
    derived = MICROGRID_YAML.parent / "settings.yaml"
    committed = ("--settings", derived) if derived.exists() else ()
    assert run_cli("generate", MICROGRID_YAML, "-o", scd, *committed).code == 0
    assert scd.read_bytes() == MICROGRID_SCD.read_bytes()
    settings = tmp_path / "settings.yaml"
    settings.write_text(yaml.safe_dump({"relays": {"R12": {
        "relay": "R12", "width_a": 85.0, "selection": [], "groups": [
            {"sGroup": 1, "lower_a": 880, "upper_a": 965, "StrVal": 440, "TmMult": 0.05,
             "curve": "very inverse/IEC"},
            {"sGroup": 2, "lower_a": 710, "upper_a": 795, "StrVal": 355, "TmMult": 0.05,
             "curve": "very inverse/IEC"}]}}}))
    with_groups = tmp_path / "g.scd"
    assert run_cli("generate", MICROGRID_YAML, "-o", with_groups, "--settings", settings).code == 0
    r12 = load(with_groups).ied("R12")
    assert r12 is not None
    assert r12.access_points[0].ldevices[0].ln0.setting_control.num_of_sgs == 2  # type: ignore[union-attr]
    cid = tmp_path / "R12.cid"
    assert run_cli("extract", MICROGRID_SCD, "--ied", "R12", "-o", cid).code == 0
    assert run_cli("validate", cid, "--xsd", xsd_dir).code == 0


SCL_HEAD = b'<SCL xmlns="http://www.iec.ch/61850/2003/SCL"><Header id="x"/>'


@pytest.mark.parametrize(("content", "message"), [
    (b"<SCL><IED", "not well-formed XML"),
    (SCL_HEAD + b"<IED/></SCL>", "<IED> missing required attribute 'name'"),
    (SCL_HEAD + b'<Communication><SubNetwork name="N"><ConnectedAP iedName="A" apName="P">'
     b'<GSE ldInst="L" cbName="c"><Address><P type="APPID">01G0</P></Address></GSE>'
     b"</ConnectedAP></SubNetwork></Communication></SCL>",
     "<P> APPID: APPID '01G0' is not hexadecimal"),
])
@pytest.mark.parametrize("command", ["inspect", "extract"])
def test_broken_input_is_one_line_and_exit_2(run_cli: Run, tmp_path: Path, content: bytes,
                                             message: str, command: str) -> None:
    path = tmp_path / "bad.scd"
    path.write_bytes(content)
    args = ["--ied", "A", "-o", tmp_path / "out.cid"] if command == "extract" else []
    result = run_cli(command, path, *args)
    assert result.code == 2
    assert result.out == ""
    (line,) = result.err.splitlines()
    assert line.startswith(f"ied scl: {path}:1: ")
    assert message in line


def test_bad_config_and_missing_files(run_cli: Run, tmp_path: Path) -> None:
    bad = tmp_path / "grid.yaml"
    bad.write_text("buses: {B1: {}}\nlines: {L12: {from: B1, to: B2}}\n")
    result = run_cli("generate", bad, "-o", tmp_path / "x.scd")
    assert (result.code, result.err.strip()) == (
        2, f"ied scl: {bad}: lines.L12 names unknown bus 'B2'")
    for args in (("inspect", tmp_path / "none.scd"),
                 ("generate", tmp_path / "none.yaml", "-o", tmp_path / "x.scd"),
                 ("extract", MICROGRID_SCD, "--ied", "R12", "-o", tmp_path / "no" / "x.cid")):
        result = run_cli(*args)
        assert result.code == 2 and len(result.err.splitlines()) == 1, result.err
    unknown = run_cli("extract", MICROGRID_SCD, "--ied", "R99", "-o", tmp_path / "x.cid")
    assert unknown.code == 2 and "no IED 'R99'" in unknown.err


def test_no_traceback_from_a_real_process(tmp_path: Path) -> None:
    path = tmp_path / "broken.scd"
    path.write_bytes(b"<SCL xmlns='http://www.iec.ch/61850/2003/SCL'><Header/><IED>")
    code = ("import sys, ied.cli as c; c.COMMAND_MODULES = ('ied.commands.scl',); "
            "sys.exit(c.main(sys.argv[1:]))")
    proc = subprocess.run([sys.executable, "-c", code, "scl", "inspect", str(path)],
                          capture_output=True, text=True, cwd=REPO, timeout=60)
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert proc.stderr.startswith("ied scl: ") and "not well-formed XML" in proc.stderr


@pytest.mark.parametrize(("content", "message"), [
    (b"<SCL><IED", "not well-formed XML"),
    (SCL_HEAD + b"<IED/></SCL>", "<IED> missing required attribute 'name'"),
])
def test_validate_cannot_read_is_exit_2(run_cli: Run, tmp_path: Path, content: bytes,
                                        message: str) -> None:
    path = tmp_path / "bad.scd"
    path.write_bytes(content)
    result = run_cli("validate", path)
    assert result.code == 2 and result.out == ""
    assert result.err.splitlines()[-1].startswith(f"ied scl: {path}:1: ")
    assert message in result.err
