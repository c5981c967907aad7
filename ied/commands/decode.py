"""`ied decode CAPTURE [--scl FILE]`: every GOOSE and SV frame of a pcap/pcapng file, one
object each; with --scl, every value named by the data set of its control block.

A malformed frame yields `{"frame": N, "error": REASON, "detail": ...}` and the run goes on;
`--strict` turns any malformed frame into exit code 1. Frames of other protocols are skipped.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from ied.commands.common import emit, scl_names
from ied.errors import EXIT_CHECK_FAILED
from ied.link.pcap import PcapReader
from ied.render import decode_packet
from ied.scl import naming


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("decode", help="decode GOOSE and SV frames of a capture")
    p.add_argument("capture", type=Path)
    p.add_argument("--json", action="store_true", help="one JSON object per line")
    p.add_argument("--strict", action="store_true", help="exit 1 if any frame is malformed")
    p.add_argument("--scl", type=Path, default=None,
                   help="SCD/CID/ICD: name every value by its control block's data set")
    p.set_defaults(func=run)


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
    names = scl_names(args.scl)
    with PcapReader(args.capture) as reader:  # an unreadable capture: PcapError, exit 2
        for packet in reader:
            record = decode_packet(packet.index, *packet.l2())
            if record is None:
                continue
            malformed += "error" in record
            if names is not None:
                names.name(record)
            if args.json:
                emit(record)
            else:
                print(_summary(record))
                for line in naming.lines(record) if names is not None else ():
                    print(line)
    if malformed:
        print(f"ied decode: {malformed} malformed frame(s)", file=sys.stderr)
    return EXIT_CHECK_FAILED if args.strict and malformed else 0
