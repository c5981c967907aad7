"""Our decoder against Wireshark's, on every capture in ../shared/interop-data/pcap.

tshark runs once per file (cached for the session): `-T json` for GOOSE, whose allData is a
tree, and `-T fields` for Sampled Values, whose files hold thousands of frames. On every
GOOSE and SV frame the two decoders must agree field by field: addresses, 802.1Q, the APPID
header, every PDU field, every allData value with its type, every SV sample and quality.
Where tshark flags a frame (an expert warning or error in GOOSE/SV, or a malformed packet),
we must reject it too; and we also reject the length and entry-count errors that tshark 4.0
lets through. REJECTED documents the reason we give for each rejected frame.
"""

from __future__ import annotations

import functools
import itertools
import json
import math
import shutil
import struct
import subprocess
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import pytest

from ied.ber import DecodeError, read_header
from ied.data import BitString, Data, UtcTime, decode_data_sequence
from ied.ethernet import parse_header
from ied.goose.pdu import GooseFrame
from ied.goose.pdu import decode_l2 as decode_goose
from ied.link.pcap import PcapWriter, read_pcap
from ied.sv.pdu import SvFrame
from ied.sv.pdu import decode_l2 as decode_sv
from tests.golden import G1, G2, G3, S1, S2

CAPTURES = Path(__file__).resolve().parents[2] / ".." / "shared" / "interop-data" / "pcap"
GOOSE, SV = b"\x88\xb8", b"\x88\xba"
PI_WARN = 0x00600000  # Wireshark expert severities: chat < note < warn < error

# (file, frame number) -> the reason we reject with, and what tshark 4.0.17 says.
REJECTED = {
    # DINA fixtures, derived from the GE F650 frame
    ("goose_malformed_set_dina.pcap", 2): "unknown-tag",       # tshark: malformed (0x1F tag)
    ("goose_malformed_set_dina.pcap", 3): "missing-field",     # allData absent; tshark: no flag
    ("goose_malformed_set_dina.pcap", 4): "missing-field",     # confRev; tshark: wrong field
    ("goose_malformed_set_dina.pcap", 5): "missing-field",     # datSet; tshark: wrong field
    ("goose_malformed_set_dina.pcap", 7): "missing-field",     # gocbRef; tshark: wrong field
    ("goose_malformed_set_dina.pcap", 8): "missing-field",     # numDatSetEntries; wrong field
    ("goose_malformed_set_dina.pcap", 9): "missing-field",     # t; tshark: wrong field
    ("goose_malformed_set_dina.pcap", 10): "truncated",        # Length 145, 133 octets follow
    ("goose_malformed_set_dina.pcap", 11): "misplaced-tag",    # [12] before allData [11]
    # zeek PR 76 fixtures
    ("goose_malformed_set_zeekpr76.pcap", 1): "entries-mismatch",  # 9 declared, 10 entries;
                                                                   # tshark: no flag
    ("goose_malformed_set_zeekpr76.pcap", 2): "bad-bit-string-padding",  # padding 8, pad bits
    ("goose_malformed_set_zeekpr76.pcap", 3): "zero-length-integer",     # INTEGER of 0 octets
    ("goose_malformed_set_zeekpr76.pcap", 4): "zero-length-integer",     # UNSIGNED of 0 octets
    ("goose_malformed_set_zeekpr76.pcap", 5): "truncated",         # Length runs past the frame
    ("goose_malformed_set_zeekpr76.pcap", 6): "length-overrun",    # array runs past allData
    ("goose_malformed_set_zeekpr76.pcap", 7): "truncated",         # Length runs past the frame
    ("goose_malformed_set_zeekpr76.pcap", 8): "length-mismatch",   # goosePdu runs past Length
}

TYPE_INDEX = {  # our Data type -> the MMS Data CHOICE number tshark prints as goose.Data
    "array": 1, "structure": 2, "boolean": 3, "bit-string": 4, "integer": 5, "unsigned": 6,
    "float32": 7, "float64": 7, "real": 8, "octet-string": 9, "visible-string": 10,
    "generalized-time": 11, "binary-time": 12, "bcd": 13, "booleanArray": 14, "objId": 15,
    "mMSString": 16, "utc-time": 17,
}
SV_FIELDS = (
    "frame.number", "eth.src", "eth.dst", "vlan.id", "vlan.priority", "vlan.dei", "sv.appid",
    "sv.length", "sv.reserve1", "sv.reserve1.s_bit", "sv.reserve2", "sv.noASDU", "sv.svID",
    "sv.datSet", "sv.smpCnt", "sv.confRev", "sv.refrTm", "sv.smpSynch", "sv.smpRate",
    "sv.smpMod", "sv.meas_value", "sv.meas_quality", "_ws.expert.severity", "_ws.malformed",
)

Pairs = list[tuple[str, Any]]  # a JSON object with its duplicate keys kept, in order


@dataclass
class Capture:
    name: str
    ours: dict[int, tuple[bytes, bytes | None, bytes | None, bytes]]  # no -> (type, dst, src, rest)
    goose: dict[int, Pairs]          # frame number -> tshark's layers
    sv: dict[int, dict[str, list[str]]]


def _tshark(args: list[str]) -> str:
    return subprocess.run(["tshark", *args], capture_output=True, text=True, check=True,
                          timeout=300).stdout


@functools.cache
def load(path: Path) -> Capture:
    """Our view and tshark's view of one capture; tshark runs once per protocol present."""
    ours = {}
    for packet in read_pcap(path):
        dst, src, rest = packet.l2()
        ethertype = rest[4:6] if rest[:2] == b"\x81\x00" else rest[:2]
        if ethertype in (GOOSE, SV):
            ours[packet.index] = (ethertype, dst, src, rest)
    kinds = {t for t, *_ in ours.values()}
    goose: dict[int, Pairs] = {}
    if GOOSE in kinds:
        packets = json.loads(_tshark(["-r", str(path), "-Y", "goose", "-T", "json"]),
                             object_pairs_hook=lambda pairs: pairs)
        for packet in packets:
            layers = first(first(packet, "_source"), "layers")
            goose[int(first(first(layers, "frame"), "frame.number"))] = layers
    sv: dict[int, dict[str, list[str]]] = {}
    if SV in kinds:
        out = _tshark(["-r", str(path), "-Y", "sv", "-o", "sv.decode_data_as_phsmeas:TRUE",
                       "-T", "fields", "-E", "separator=/t", "-E", "occurrence=a",
                       "-E", "aggregator=|", *(a for f in SV_FIELDS for a in ("-e", f))])
        for line in out.splitlines():
            values = dict(zip(SV_FIELDS, line.split("\t"), strict=True))
            sv[int(values["frame.number"])] = {k: v.split("|") if v else [] for k, v in
                                               values.items()}
    return Capture(path.name, ours, goose, sv)


def first(pairs: Pairs, key: str, default: Any = None) -> Any:
    return next((v for k, v in pairs if k == key), default)


def _walk(value: Any) -> Any:
    """Every (key, value) in a parsed JSON tree."""
    if isinstance(value, list):
        for item in value:
            if isinstance(item, tuple):
                yield item
                yield from _walk(item[1])
            else:
                yield from _walk(item)


def goose_flagged(layers: Pairs) -> list[str]:
    """tshark's complaints about the GOOSE layer: experts of warning and above, malformed."""
    found = []
    for key, value in layers:
        if key in ("frame", "eth", "sll", "vlan"):
            continue
        pairs = [(key, value), *_walk(value)]
        if any(k == "_ws.malformed" for k, _ in pairs):
            found.append("malformed")
        for k, v in pairs:
            if k == "_ws.expert" and int(first(v, "_ws.expert.severity", "0")) >= PI_WARN:
                found.append(first(v, "_ws.expert.message", "expert"))
    return found


def tshark_time(text: str) -> int:
    """'Jan  2, 2000 02:46:11.258165836 UTC' -> nanoseconds since 1970."""
    stamp, nanos = text.removesuffix(" UTC").rsplit(".", 1)
    seconds = datetime.strptime(stamp, "%b %d, %Y %H:%M:%S").replace(tzinfo=UTC).timestamp()
    return int(seconds) * 10**9 + int(nanos)


def our_time(t: UtcTime) -> int:
    return t.seconds * 10**9 + t.fraction * 10**9 // 2**24


class Mismatches(list[str]):
    def check(self, where: str, ours: object, theirs: object) -> None:
        if ours != theirs:
            self.append(f"{where}: ours {ours!r}, tshark {theirs!r}")


def compare_data(out: Mismatches, where: str, ours: tuple[Data, ...], tree: Pairs) -> None:
    theirs = [(int(v), t) for (k, v), (_, t) in itertools.pairwise(tree)
              if k == "goose.Data"]
    out.check(f"{where} count", len(ours), len(theirs))
    for i, (item, (index, leaf)) in enumerate(zip(ours, theirs, strict=False)):
        at = f"{where}[{i}]"
        out.check(f"{at} type", TYPE_INDEX[item.type], index)
        compare_value(out, at, item, leaf)


def compare_value(out: Mismatches, at: str, item: Data, leaf: Pairs) -> None:
    kind, value = item
    name = "goose." + kind.replace("-", "_")
    if kind in ("array", "structure"):
        members: tuple[Data, ...] = value  # type: ignore[assignment]
        out.check(f"{at} members", str(len(members)), first(leaf, name))
        compare_data(out, at, members, first(leaf, name + "_tree", []))
    elif kind in ("bit-string", "booleanArray"):
        content = value.content()  # type: ignore[union-attr]
        out.check(f"{at} padding", str(content[0]), first(leaf, "ber.bitstring.padding"))
        out.check(f"{at} bits", content[1:].hex(":"), first(leaf, name))
    elif kind == "boolean":
        out.check(at, str(int(value)), first(leaf, name))  # type: ignore[call-overload]
    elif kind in ("integer", "unsigned", "bcd", "visible-string"):
        out.check(at, str(value), first(leaf, name))
    elif kind in ("float32", "float64"):
        # tshark shows the raw floating-point octets, and the value for float32 only
        width, fmt = (8, ">f") if kind == "float32" else (11, ">d")
        raw = bytes((width,)) + struct.pack(fmt, value)
        out.check(f"{at} octets", raw.hex(":"), first(leaf, "goose.floating_point"))
        if kind == "float32":
            shown = float(first(leaf, "goose.float_value", "nan"))
            if not math.isclose(shown, value, rel_tol=1e-6):  # type: ignore[arg-type]
                out.append(f"{at}: ours {value!r}, tshark {shown!r}")
    elif kind == "real":
        shown = float(first(leaf, name, "nan"))
        if not math.isclose(shown, value, rel_tol=1e-12):  # type: ignore[arg-type]
            out.append(f"{at}: ours {value!r}, tshark {shown!r}")
    elif kind in ("octet-string", "binary-time"):
        out.check(at, value.hex(":"), first(leaf, name))  # type: ignore[union-attr]
    elif kind == "objId":
        out.check(at, ".".join(map(str, value)), first(leaf, name))  # type: ignore[call-overload]
    elif kind == "mMSString":
        # tshark 4.0 shows mMSString as ASCII, one U+FFFD per other octet
        shown = value.encode("utf-8").decode("ascii", "replace")  # type: ignore[union-attr]
        out.check(at, shown, first(leaf, name))
    elif kind == "utc-time":
        stamp = first(leaf, name)
        out.check(at, our_time(value), stamp and tshark_time(stamp))  # type: ignore[arg-type]
    else:
        out.check(at, value, first(leaf, name))


def compare_all_data(rest: bytes, element: Pairs) -> Mismatches:
    """allData alone, for a frame rejected for its entry count only (Wireshark decodes it)."""
    header = parse_header(None, None, rest)
    _, start, end = read_header(rest, header.apdu_start, header.apdu_stop)
    while True:
        tag, field_start, field_end = read_header(rest, start, end)
        if tag == 0xAB:
            break
        start = field_end
    out = Mismatches()
    compare_data(out, "allData", decode_data_sequence(rest, field_start, field_end),
                 first(element, "goose.allData_tree", []))
    return out


def compare_header(out: Mismatches, frame: GooseFrame | SvFrame, layers: Pairs) -> None:
    h = frame.header
    eth, sll, vlan = first(layers, "eth"), first(layers, "sll"), first(layers, "vlan")
    if eth is not None:
        out.check("eth.dst", h.dst and h.dst.hex(":"), first(eth, "eth.dst"))
        out.check("eth.src", h.src and h.src.hex(":"), first(eth, "eth.src"))
    else:
        out.check("dst of a cooked capture", h.dst, None)
        out.check("sll.src.eth", h.src and h.src.hex(":"), first(sll, "sll.src.eth"))
    if vlan is None:
        out.check("vlan", h.vlan_id, None)
    else:
        out.check("vlan.id", str(h.vlan_id), first(vlan, "vlan.id"))
        out.check("vlan.priority", str(h.vlan_priority), first(vlan, "vlan.priority"))
        out.check("vlan.dei", str(h.vlan_dei), first(vlan, "vlan.dei"))


def compare_goose(frame: GooseFrame, layers: Pairs) -> Mismatches:
    out = Mismatches()
    compare_header(out, frame, layers)
    h, p = frame.header, frame.pdu
    g = first(layers, "goose")
    out.check("goose.appid", h.appid, int(first(g, "goose.appid"), 16))
    out.check("goose.length", str(h.length), first(g, "goose.length"))
    out.check("goose.reserve1", h.reserved1, int(first(g, "goose.reserve1"), 16))
    out.check("s_bit", str(int(h.simulation_bit)),
              first(first(g, "goose.reserve1_tree"), "goose.reserve1.s_bit"))
    out.check("goose.reserve2", h.reserved2, int(first(g, "goose.reserve2"), 16))
    e = first(g, "goose.goosePdu_element")
    for ours, key in ((p.gocb_ref, "gocbRef"), (p.time_allowed_to_live, "timeAllowedtoLive"),
                      (p.dat_set, "datSet"), (p.go_id, "goID"), (p.st_num, "stNum"),
                      (p.sq_num, "sqNum"), (int(p.simulation), "simulation"),
                      (p.conf_rev, "confRev"), (int(p.nds_com), "ndsCom"),
                      (p.num_dat_set_entries, "numDatSetEntries")):
        out.check(f"goose.{key}", None if ours is None else str(ours), first(e, f"goose.{key}"))
    out.check("goose.t", our_time(p.t), tshark_time(first(e, "goose.t")))
    out.check("goose.allData", str(len(p.all_data)), first(e, "goose.allData"))
    compare_data(out, "allData", p.all_data, first(e, "goose.allData_tree", []))
    return out


def compare_sv(frame: SvFrame, fields: dict[str, list[str]]) -> Mismatches:
    out = Mismatches()
    h, asdus = frame.header, frame.asdus
    out.check("eth.dst", [h.dst.hex(":")] if h.dst else [], fields["eth.dst"])
    out.check("eth.src", [h.src.hex(":")] if h.src else [], fields["eth.src"])
    for ours, key in ((h.vlan_id, "vlan.id"), (h.vlan_priority, "vlan.priority"),
                      (h.vlan_dei, "vlan.dei"), (h.length, "sv.length"),
                      (int(h.simulation_bit), "sv.reserve1.s_bit"), (len(asdus), "sv.noASDU")):
        out.check(key, [] if ours is None else [str(ours)], fields[key])
    out.check("sv.appid", h.appid, int(fields["sv.appid"][0], 16))
    out.check("sv.reserve1", h.reserved1, int(fields["sv.reserve1"][0], 16))
    out.check("sv.reserve2", h.reserved2, int(fields["sv.reserve2"][0], 16))

    def column(values: list[object | None]) -> list[str]:
        return [str(v) for v in values if v is not None]

    out.check("sv.svID", column([a.sv_id for a in asdus]), fields["sv.svID"])
    out.check("sv.datSet", column([a.dat_set for a in asdus]), fields["sv.datSet"])
    out.check("sv.smpCnt", column([a.smp_cnt for a in asdus]), fields["sv.smpCnt"])
    out.check("sv.confRev", column([a.conf_rev for a in asdus]), fields["sv.confRev"])
    out.check("sv.smpSynch", column([a.smp_synch for a in asdus]), fields["sv.smpSynch"])
    out.check("sv.smpRate", column([a.smp_rate for a in asdus]), fields["sv.smpRate"])
    out.check("sv.smpMod", column([a.smp_mod for a in asdus]), fields["sv.smpMod"])
    out.check("sv.refrTm", [our_time(a.refr_tm) for a in asdus if a.refr_tm],
              [tshark_time(t) for t in fields["sv.refrTm"]])
    samples = [s for a in asdus for s in a.samples]
    out.check("sv.meas_value", [str(v) for v, _ in samples], fields["sv.meas_value"])
    out.check("sv.meas_quality", [f"0x{q:08x}" for _, q in samples], fields["sv.meas_quality"])
    return out


def _names() -> list[str]:
    return sorted(p.name for p in CAPTURES.iterdir()) if CAPTURES.is_dir() else ["(missing)"]


@pytest.fixture(autouse=True)
def needs_tshark() -> None:
    if shutil.which("tshark") is None:
        pytest.skip("tshark is not installed")


@pytest.fixture
def captures() -> Path:
    if not CAPTURES.is_dir():
        pytest.skip(f"interop captures not found at {CAPTURES.resolve()}")
    return CAPTURES


def disagreements(capture: Capture) -> list[str]:
    """Every way our decoding of a capture differs from tshark's and from REJECTED."""
    name = capture.name
    problems: list[str] = []
    for number, (ethertype, dst, src, rest) in sorted(capture.ours.items()):
        try:
            frame = (decode_goose if ethertype == GOOSE else decode_sv)(dst, src, rest)
        except DecodeError as exc:
            expected = REJECTED.get((name, number))
            if expected != exc.reason:
                problems.append(f"frame {number}: rejected as {exc.reason!r} ({exc}), "
                                f"expected {expected!r}")
            elif exc.reason == "entries-mismatch":  # the values themselves must still agree
                element = first(first(capture.goose[number], "goose"), "goose.goosePdu_element")
                problems += [f"frame {number}: {m}" for m in compare_all_data(rest, element)]
            continue
        if (name, number) in REJECTED:
            problems.append(f"frame {number}: accepted, expected {REJECTED[(name, number)]!r}")
            continue
        if ethertype == GOOSE:
            layers = capture.goose.get(number)
            if layers is None:
                problems.append(f"frame {number}: tshark does not see GOOSE")
                continue
            if flags := goose_flagged(layers):
                problems.append(f"frame {number}: accepted, but tshark flags {flags}")
            assert isinstance(frame, GooseFrame)
            problems += [f"frame {number}: {m}" for m in compare_goose(frame, layers)]
        else:
            fields = capture.sv.get(number)
            if fields is None:
                problems.append(f"frame {number}: tshark does not see SV")
                continue
            if fields["_ws.malformed"] or any(int(s) >= PI_WARN
                                              for s in fields["_ws.expert.severity"]):
                problems.append(f"frame {number}: accepted, but tshark flags it")
            assert isinstance(frame, SvFrame)
            problems += [f"frame {number}: {m}" for m in compare_sv(frame, fields)]
    return problems


@pytest.mark.parametrize("name", _names())
def test_capture_agrees_with_tshark(captures: Path, name: str) -> None:
    capture = load(captures / name)
    assert capture.ours, f"{name} holds no GOOSE or SV frame"
    problems = disagreements(capture)
    assert not problems, "\n".join(problems[:40])


def test_golden_frames_agree_with_tshark(tmp_path: Path) -> None:
    """The hand-written golden vectors, decoded by tshark: an independent check of them."""
    path = tmp_path / "golden.pcap"
    with PcapWriter(path) as writer:
        for frame in (G1, G2, G3, S1, S2):
            writer.write(frame, 1600000000.0)
    capture = load(path)
    assert len(capture.ours) == 5
    problems = disagreements(capture)
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize("name", sorted({n for n, _ in REJECTED}))
def test_every_frame_tshark_flags_is_one_we_reject(captures: Path, name: str) -> None:
    capture = load(captures / name)
    flagged = {n for n, layers in capture.goose.items() if goose_flagged(layers)}
    rejected = {n for file, n in REJECTED if file == name}
    assert flagged, "the malformed sets must give tshark something to flag"
    assert flagged <= rejected
    # and the ones tshark misses, which Wireshark 4.0 does not check
    assert {REJECTED[(name, n)] for n in rejected - flagged} <= {"entries-mismatch",
                                                                 "missing-field"}


def test_time_conversions_agree_on_a_known_value() -> None:
    t = UtcTime(0x386EBBF3, 0x421728, 0x0A)   # the GE F650 frame's t
    assert our_time(t) == tshark_time("Jan  2, 2000 02:46:11.258165836 UTC")
    assert BitString.from_content(3, b"\x00\x00").content().hex(":") == "03:00:00"
