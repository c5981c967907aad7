"""`ied demo`: a GOOSE demo in network namespaces, with a capture and a report.

Two publishers (one VLAN-tagged, one untagged) and a supervising subscriber on a lab bridge;
the bridge is captured to a pcap that Wireshark opens, and a Markdown report sums up what
crossed the wire and what the subscriber made of it.
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
from collections import Counter, defaultdict
from pathlib import Path
from typing import Any

from ied.errors import UsageError
from ied.fleet.lab import Lab, LabError
from ied.link.pcap import PcapReader
from ied.render import decode_packet
from ied.runtime.child_output import LineReader, has_event

PUBLISHERS = (
    ("pub1", ["--appid", "0x1001", "--dst", "01-0C-CD-01-00-01", "--vlan-id", "10",
              "--gocbref", "R12PROT/LLN0$GO$gcbStatus", "--datset", "R12PROT/LLN0$dsStatus",
              "--goid", "R12", "--values", "bool:false,bool:false,int:1,float:0.0"]),
    ("pub2", ["--appid", "0x1002", "--dst", "01-0C-CD-01-00-02",
              "--gocbref", "R21PROT/LLN0$GO$gcbStatus", "--datset", "R21PROT/LLN0$dsStatus",
              "--goid", "R21", "--values", "bool:false,bits:0110,uint:7,string:healthy"]),
)
LISTEN_TIMEOUT = 60.0  # seconds for the subscriber to start listening on a loaded machine


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("demo", help="GOOSE demo in namespaces: capture and report")
    p.add_argument("--out", type=Path, default=Path("out"), help="output folder")
    p.add_argument("--changes", type=int, default=4, help="state changes per publisher")
    p.add_argument("--change-every", type=float, default=400.0, help="ms between changes")
    p.set_defaults(func=run)


def _progress(text: str) -> None:
    print(f"demo: {text}", file=sys.stderr, flush=True)


def summarise(capture: Path) -> dict[str, Any]:
    streams: dict[str, dict[str, Any]] = defaultdict(
        lambda: {"frames": 0, "stNum": set(), "max_sqNum": 0})
    malformed = 0
    with PcapReader(capture) as reader:
        for packet in reader:
            record = decode_packet(packet.index, *packet.l2())
            if record is None:
                continue
            if "error" in record:
                malformed += 1
                continue
            s = streams[record["gocbRef"]]
            s["frames"] += 1
            s["stNum"].add(record["stNum"])
            s["max_sqNum"] = max(s["max_sqNum"], record["sqNum"])
            s["appid"], s["vlan_id"] = record["appid"], record["vlan_id"]
    return {"streams": {k: {**v, "stNum": sorted(v["stNum"])} for k, v in streams.items()},
            "malformed": malformed}


def tshark_expert(capture: Path) -> str | None:
    if shutil.which("tshark") is None:
        return None
    out = subprocess.run(["tshark", "-r", str(capture), "-q", "-z", "expert"],
                         capture_output=True, text=True, check=False)
    return out.stdout.strip() or "no expert information"


def run(args: argparse.Namespace) -> int:
    if args.changes < 1 or args.change_every <= 0:
        raise UsageError("need --changes >= 1 and --change-every > 0")
    args.out.mkdir(parents=True, exist_ok=True)
    capture_path = (args.out / "demo.pcap").resolve()
    events_path = args.out / "demo-subscriber.jsonl"
    me = [sys.executable, "-m", "ied"]
    _progress("building the lab: a bridge and three host namespaces")
    with Lab("demo") as lab, events_path.open("wb") as events_file:
        hosts = {name: lab.add_host(name) for name in ("pub1", "pub2", "sub")}
        capture = lab.capture(capture_path)
        _progress(f"capturing the bridge to {capture_path}")
        sub = hosts["sub"].popen([*me, "subscribe", "--iface", "eth0", "--json"],
                                 stdout=events_file, stderr=subprocess.PIPE)
        assert sub.stderr is not None
        LineReader(sub.stderr, "the subscriber", sub).expect(has_event("listening"),
                                                             LISTEN_TIMEOUT)
        _progress("subscriber listening; starting the publishers")
        pubs = [hosts[name].popen([*me, "publish", "--iface", "eth0", "--vary",
                                   "--count", str(args.changes),
                                   "--change-every", str(args.change_every), *flags],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
                for name, flags in PUBLISHERS]
        for proc in pubs:
            _, err = proc.communicate(timeout=args.changes * args.change_every / 1000 + 30)
            if proc.returncode:
                raise LabError(f"publisher failed: {err.decode().strip()}")
        _progress("publishers done; stopping the subscriber and the capture")
        sub.terminate()
        sub.wait(timeout=10)
        stats = capture.stop()
    summary = summarise(capture_path)
    events = [json.loads(line) for line in events_path.read_text().splitlines() if line]
    kinds = Counter(f"{e['event']}:{e['reason']}" for e in events)
    expert = tshark_expert(capture_path)
    report = args.out / "demo-report.md"
    lines = [
        "# GOOSE demo report", "",
        f"Capture: `{capture_path.name}` — {stats.captured} frames captured, "
        f"{stats.dropped} dropped by the kernel, {summary['malformed']} malformed.", "",
        "| gocbRef | APPID | VLAN | frames | stNum seen | highest sqNum |",
        "|---|---|---|---|---|---|",
    ]
    for ref, s in sorted(summary["streams"].items()):
        lines.append(f"| {ref} | 0x{s['appid']:04X} | {s['vlan_id']} | {s['frames']} | "
                     f"{s['stNum']} | {s['max_sqNum']} |")
    lines += ["", "Subscriber events (`demo-subscriber.jsonl`):", ""]
    lines += [f"- {k}: {n}" for k, n in sorted(kinds.items())]
    if expert is not None:
        lines += ["", "tshark expert information:", "", "```", expert, "```"]
    report.write_text("\n".join(lines) + "\n")
    print(report.read_text())
    _progress(f"report written to {report}")
    return 0
