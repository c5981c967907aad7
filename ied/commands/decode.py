"""`ied decode CAPTURE`: every GOOSE and SV frame of a pcap/pcapng file, one object each.

A malformed frame yields `{"frame": N, "error": REASON, "detail": ...}` and the run goes on;
`--strict` turns any malformed frame into exit code 1. Frames of other protocols are skipped.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from ied.ber import DecodeError
from ied.cli import EXIT_CHECK_FAILED, UsageError
from ied.commands.common import emit
from ied.goose import pdu as goose
from ied.goose.stream import GOOSE_ETHERTYPE
from ied.link.pcap import PcapError, PcapReader
from ied.render import goose_json, sv_json
from ied.sv import pdu as sv
from ied.sv.stream import SV_ETHERTYPE


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("decode", help="decode GOOSE and SV frames of a capture")
    p.add_argument("capture", type=Path)
    p.add_argument("--json", action="store_true", help="one JSON object per line")
    p.add_argument("--strict", action="store_true", help="exit 1 if any frame is malformed")
    p.set_defaults(func=run)


def ethertype_of(rest: bytes) -> int | None:
    """The EtherType behind an optional 802.1Q tag."""
    offset = 4 if rest[:2] == b"\x81\x00" else 0
    if len(rest) < offset + 2:
        return None
    return int.from_bytes(rest[offset : offset + 2], "big")


def decode_packet(index: int, dst: bytes | None, src: bytes | None, rest: bytes
                  ) -> dict[str, Any] | None:
    kind = ethertype_of(rest)
    try:
        if kind == GOOSE_ETHERTYPE:
            return goose_json(index, goose.decode_l2(dst, src, rest))
        if kind == SV_ETHERTYPE:
            return sv_json(index, sv.decode_l2(dst, src, rest))
    except DecodeError as exc:
        protocol = "goose" if kind == GOOSE_ETHERTYPE else "sv"
        return {"frame": index, "protocol": protocol, "error": exc.reason,
                "detail": str(exc)}
    return None


def _summary(record: dict[str, Any]) -> str:
    if "error" in record:
        return f"{record['frame']:>6} {record['protocol']:<5} MALFORMED {record['detail']}"
    if record["protocol"] == "goose":
        return (f"{record['frame']:>6} goose {record['src']} -> {record['dst']} "
                f"appid=0x{record['appid']:04X} {record['gocbRef']} stNum={record['stNum']} "
                f"sqNum={record['sqNum']} entries={record['numDatSetEntries']}")
    first = record["asdus"][0]
    return (f"{record['frame']:>6} sv    {record['src']} -> {record['dst']} "
            f"appid=0x{record['appid']:04X} {first['svID']} smpCnt={first['smpCnt']} "
            f"noASDU={record['noASDU']}")


def run(args: argparse.Namespace) -> int:
    malformed = 0
    try:
        with PcapReader(args.capture) as reader:
            for packet in reader:
                record = decode_packet(packet.index, *packet.l2())
                if record is None:
                    continue
                malformed += "error" in record
                if args.json:
                    emit(record)
                else:
                    print(_summary(record))
    except FileNotFoundError:
        raise UsageError(f"{args.capture}: no such file") from None
    except PcapError as exc:
        raise UsageError(str(exc)) from None
    if malformed:
        print(f"ied decode: {malformed} malformed frame(s)", file=sys.stderr)
    return EXIT_CHECK_FAILED if args.strict and malformed else 0
