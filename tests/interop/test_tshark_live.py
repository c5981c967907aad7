"""Wireshark's dissector on our own live traffic: GOOSE from `ied publish` (every Data type
the command line takes, tagged and untagged, simulation and ndsCom) and Sampled Values from
ied.sv.publisher over a RawLink, captured on the lab bridge. tshark must report no expert
info at all, and `ied decode --json` must agree with tshark's decode on every field tshark
shows (each tshark field is taken off as it is compared; one left over fails the test)."""

from __future__ import annotations

import json
import shutil
import struct
import subprocess
import sys
from datetime import datetime
from pathlib import Path
from typing import Any

import pytest

from ied.data import BitString
from ied.fleet.lab import Lab
from ied.sv.publisher import SvPublisher
from ied.sv.stream import SvStreamConfig
from tests.interop.interop_support import ALL_VALUES, REPO, TIMEOUT, finish, ied, stop_after

pytestmark = [pytest.mark.interop, pytest.mark.netns]

# tshark's number of each MMS Data CHOICE alternative, as it lists them in goose.Data
_DATA_TAGS = {"boolean": 3, "bit-string": 4, "integer": 5, "unsigned": 6, "float32": 7,
              "float64": 7, "octet-string": 9, "visible-string": 10, "utc-time": 17}
# tshark's break-down of a quality word into its bits: derived from sv.meas_quality
_DERIVED = frozenset({"sv.meas_quality_tree"})
# Fields of ours that tshark 4.0 does not show
_NOT_IN_TSHARK = {"goose": {"t_quality"}, "sv": set()}


def _tshark(*args: str) -> str:
    done = subprocess.run(["tshark", *args], capture_output=True, text=True, timeout=TIMEOUT,
                          check=False)
    assert done.returncode == 0, done.stderr
    return done.stdout


class _Fields:
    """One tshark JSON object whose fields are taken one by one, so that leftovers show."""

    def __init__(self, tree: dict[str, Any], where: str) -> None:
        self.tree = dict(tree)
        self.where = where

    def take(self, key: str) -> Any:
        assert key in self.tree, f"tshark shows no {key} in {self.where}: {self.tree}"
        return self.tree.pop(key)

    def take_optional(self, key: str) -> Any:
        return self.tree.pop(key, None)

    def sub(self, key: str) -> _Fields:
        return _Fields(self.take(key), f"{self.where}/{key}")

    def done(self) -> None:
        left = {k: v for k, v in self.tree.items() if k not in _DERIVED}
        assert not left, f"tshark fields not compared in {self.where}: {left}"


def _as_list(value: Any) -> list[Any]:
    """--no-duplicate-keys gives a list for a repeated field, the value itself otherwise."""
    return value if isinstance(value, list) else [value]


def _number(text: str) -> int:
    return int(text, 0)


def _tshark_time(text: str) -> str:
    """'Nov 14, 2023 22:13:20.250000000 UTC' -> our ISO form (microseconds, truncated)."""
    whole, fraction = text.removesuffix(" UTC").split(".")
    stamp = datetime.strptime(whole, "%b %d, %Y %H:%M:%S")
    return f"{stamp:%Y-%m-%dT%H:%M:%S}.{fraction[:6]}Z"


def _data(tag: str, tree: dict[str, Any], kind: str) -> dict[str, Any]:
    """One allData member as tshark shows it, in our JSON shape; `kind` is our type name,
    which tshark's tag number and octets must bear out."""
    fields = _Fields(tree, "goose.Data_tree")
    assert int(tag) == _DATA_TAGS[kind], f"tshark reads Data tag {tag} for our {kind}"
    value: Any
    if kind == "boolean":
        value = fields.take("goose.boolean") == "1"
    elif kind in ("integer", "unsigned"):
        value = int(fields.take(f"goose.{kind}"))
    elif kind in ("float32", "float64"):
        raw = bytes.fromhex(fields.take("goose.floating_point").replace(":", ""))
        fmt = ">f" if kind == "float32" else ">d"
        assert raw[0] == (8 if kind == "float32" else 11) and len(raw) == 1 + struct.calcsize(fmt)
        value = struct.unpack(fmt, raw[1:])[0]
        shown = fields.take_optional("goose.float_value")  # tshark prints float32 values only
        assert (shown is not None) == (kind == "float32")
        assert shown is None or struct.pack(">f", float(shown)) == raw[1:]
    elif kind == "visible-string":
        value = fields.take("goose.visible_string")
    elif kind == "octet-string":
        value = fields.take("goose.octet_string").replace(":", "")
    elif kind == "bit-string":
        padding = int(fields.take("ber.bitstring.padding"))
        octets = bytes.fromhex(fields.take("goose.bit_string").replace(":", ""))
        value = BitString.from_content(padding, octets).bits
    else:
        value = _tshark_time(fields.take("goose.utc_time"))
    fields.done()
    return {"type": kind, "value": value}


def _header(layers: dict[str, Any], proto: str, view: dict[str, Any]) -> _Fields:
    """Ethernet, 802.1Q and the APPID header, into `view`; the protocol layer's fields back."""
    eth = _Fields(layers["eth"], "eth")
    view.update(frame=int(layers["frame"]["frame.number"]), src=eth.take("eth.src"),
                dst=eth.take("eth.dst"), vlan_id=None, vlan_priority=None)
    if "vlan" in layers:
        vlan = _Fields(layers["vlan"], "vlan")
        view.update(vlan_id=int(vlan.take("vlan.id")),
                    vlan_priority=int(vlan.take("vlan.priority")))
        assert vlan.take("vlan.dei") == "0"
        assert _number(vlan.take("vlan.etype")) == {"goose": 0x88B8, "sv": 0x88BA}[proto]
        vlan.done()
    fields = _Fields(layers[proto], proto)
    reserved1 = fields.sub(f"{proto}.reserve1_tree")
    view.update(
        protocol=proto, appid=_number(fields.take(f"{proto}.appid")),
        length=int(fields.take(f"{proto}.length")),
        reserved1=_number(fields.take(f"{proto}.reserve1")),
        reserved2=_number(fields.take(f"{proto}.reserve2")),
        simulation_bit=reserved1.take(f"{proto}.reserve1.s_bit") == "1",
    )
    reserved1.done()
    return fields


def _goose_view(layers: dict[str, Any], ours: dict[str, Any]) -> dict[str, Any]:
    view: dict[str, Any] = {}
    fields = _header(layers, "goose", view)
    pdu = fields.sub("goose.goosePdu_element")
    view.update({
        "gocbRef": pdu.take("goose.gocbRef"),
        "timeAllowedtoLive": int(pdu.take("goose.timeAllowedtoLive")),
        "datSet": pdu.take("goose.datSet"),
        "goID": pdu.take_optional("goose.goID"),
        "t": _tshark_time(pdu.take("goose.t")),
        "stNum": int(pdu.take("goose.stNum")),
        "sqNum": int(pdu.take("goose.sqNum")),
        "simulation": pdu.take("goose.simulation") == "1",
        "confRev": int(pdu.take("goose.confRev")),
        "ndsCom": pdu.take("goose.ndsCom") == "1",
        "numDatSetEntries": int(pdu.take("goose.numDatSetEntries")),
    })
    count = int(pdu.take("goose.allData"))
    all_data = pdu.sub("goose.allData_tree")
    tags = _as_list(all_data.take("goose.Data"))
    trees = _as_list(all_data.take("goose.Data_tree"))
    assert count == len(tags) == len(trees) == len(ours["allData"])
    view["allData"] = [_data(tag, tree, mine["type"])
                       for tag, tree, mine in zip(tags, trees, ours["allData"], strict=True)]
    for part in (all_data, pdu, fields):
        part.done()
    return view


def _asdu_view(tree: dict[str, Any], ours: dict[str, Any]) -> dict[str, Any]:
    """One ASDU as tshark shows it, in our shape. Optional fields our publisher does not send
    (refrTm, smpRate, smpMod, ...) are absent from the frame: tshark shows nothing and our
    record holds None, which the caller checks."""
    asdu = _Fields(tree, "sv.ASDU_element")
    meas = asdu.sub("PhsMeas1")
    values = _as_list(meas.take("sv.meas_value"))
    qualities = _as_list(meas.take("sv.meas_quality"))
    meas.done()
    view = {
        "svID": asdu.take("sv.svID"),
        "smpCnt": int(asdu.take("sv.smpCnt")),
        "confRev": int(asdu.take("sv.confRev")),
        "smpSynch": int(asdu.take("sv.smpSynch")),
        "samples": [{"value": int(v), "quality": _number(q)}
                    for v, q in zip(values, qualities, strict=True)],
    }
    if ours["datSet"] is not None:
        view["datSet"] = asdu.take("sv.datSet")
    asdu.done()
    absent = {key: value for key, value in ours.items() if key not in view}
    assert all(value is None for value in absent.values()), absent
    return view


def _sv_view(layers: dict[str, Any], ours: dict[str, Any]) -> dict[str, Any]:
    view: dict[str, Any] = {}
    fields = _header(layers, "sv", view)
    pdu = fields.sub("sv.savPdu_element")
    view["noASDU"] = int(pdu.take("sv.noASDU"))
    assert int(pdu.take("sv.seqASDU")) == view["noASDU"]
    seq = pdu.sub("sv.seqASDU_tree")
    trees = _as_list(seq.take("sv.ASDU_element"))
    view["asdus"] = [_asdu_view(tree, mine)
                     for tree, mine in zip(trees, ours["asdus"], strict=True)]
    for part in (seq, pdu, fields):
        part.done()
    return view


def _send_sv(host_link: Any, config: SvStreamConfig, samples: int) -> int:
    """Publish `samples` samples of ramp values; return the number of frames sent."""
    publisher = SvPublisher(config, host_link.mac, simulation=config.vlan_id is not None)
    frames = 0
    for n in range(samples):
        values = tuple((n * 1000 + ch) * (-1) ** ch for ch in range(config.num_channels))
        qualities = tuple((0x2000 if ch == 1 else 0) | (n % 2) for ch in range(config.num_channels))
        frame = publisher.sample(values, qualities)
        if frame is not None:
            host_link.send(frame)
            frames += 1
    return frames


def test_tshark_agrees_with_ied_decode_on_live_traffic(lab: Lab, tmp_path: Path) -> None:
    if shutil.which("tshark") is None:
        pytest.skip("tshark is not installed")
    pub = lab.add_host("pub")
    path = tmp_path / "live.pcap"
    capture = lab.capture(path)
    common = ["publish", "--iface", "eth0", "--values", ALL_VALUES, "--vary", "--count", "2",
              "--change-every", "10", "--min-time", "2", "--max-time", "4", "--json"]
    sent = 0
    for extra in (
        ["--goid", "plain"],
        ["--vlan-id", "0x105", "--vlan-priority", "6", "--simulation", "--nds-com",
         "--appid", "0x3FFF", "--gocbref", "SIMLD/LLN0$GO$gcbSim", "--conf-rev", "70000"],
        ["--vlan-id", "0", "--vlan-priority", "7", "--dst", "01-0C-CD-01-01-FF"],
    ):
        sent += len(finish(ied(pub, *common, *extra), "ied publish").splitlines())
    link = pub.socket()
    mac = bytes.fromhex("010ccd040001")
    sent += _send_sv(link, SvStreamConfig(mac, 0x4000, "MU01", "MU01LD/LLN0$PhsMeas1",
                                          smp_rate=4000, num_channels=8), 5)
    sent += _send_sv(link, SvStreamConfig(mac, 0x4001, "MU02", None, vlan_id=9, vlan_priority=5,
                                          no_asdu=2, num_channels=4), 6)
    assert len(stop_after(capture, sent)) == sent

    expert = _tshark("-r", str(path), "-z", "expert", "-q")
    assert expert.strip() == "", f"tshark expert info on our traffic:\n{expert}"

    decoded = subprocess.run([sys.executable, "-m", "ied", "decode", "--json", "--strict",
                              str(path)], cwd=REPO, capture_output=True, text=True,
                             timeout=TIMEOUT, check=False)
    assert decoded.returncode == 0, decoded.stderr
    ours = [json.loads(line) for line in decoded.stdout.splitlines()]
    theirs = json.loads(_tshark("-r", str(path), "-T", "json", "--no-duplicate-keys",
                                "-o", "sv.decode_data_as_phsmeas:TRUE", "-Y", "goose || sv"))
    assert len(ours) == len(theirs) == sent
    kinds = set()
    for mine, packet in zip(ours, theirs, strict=True):
        layers = packet["_source"]["layers"]
        proto = mine["protocol"]
        view = (_goose_view if proto == "goose" else _sv_view)(layers, mine)
        assert set(mine) - set(view) == _NOT_IN_TSHARK[proto]
        expected = {key: mine[key] for key in view}
        if proto == "sv":
            expected["asdus"] = [{key: a[key] for key in v}
                                 for a, v in zip(mine["asdus"], view["asdus"], strict=True)]
        assert view == expected
        kinds.add((proto, mine["vlan_id"] is not None, mine["simulation_bit"]))
    assert kinds == {("goose", False, False), ("goose", True, True), ("goose", True, False),
                     ("sv", False, False), ("sv", True, True)}
