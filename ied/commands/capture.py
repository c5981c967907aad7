"""`ied capture`: GOOSE and SV frames of an interface into a pcap that Wireshark opens.

The tap of the compose file (its `tap` service) and of any LAN the operator points it at:
the raw link's kernel filter keeps only GOOSE (0x88B8) and SV (0x88BA), directly or behind
a VLAN tag, and puts back the 802.1Q tag the kernel strips, so the file holds the frames as
they were on the wire. It needs no tcpdump in the image. Every frame is flushed as written,
so a file copied or opened while the capture runs is whole up to its last frame.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from ied.commands.common import add_iface_args, open_link
from ied.errors import UsageError
from ied.link.pcap import PcapWriter
from ied.runtime.logging import configure, get_logger
from ied.runtime.loop import Loop


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("capture", help="write the GOOSE and SV frames of an interface "
                                              "to a pcap (Wireshark)")
    add_iface_args(p)
    p.add_argument("-w", "--write", type=Path, required=True, metavar="FILE",
                   help="pcap file to write (nanosecond timestamps; replaced if it exists)")
    p.add_argument("--count", type=int, default=None, help="stop after N frames")
    p.add_argument("--duration", type=float, default=None, help="stop after S seconds")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    if args.count is not None and args.count < 1:
        raise UsageError("--count must be at least 1")
    if args.duration is not None and args.duration <= 0:
        raise UsageError("--duration must be positive")
    configure()
    log = get_logger(command="capture")
    written = 0
    with open_link(args) as link:  # first: a refused link leaves no empty file behind
        try:
            pcap = PcapWriter(args.write, flush=True)
        except OSError as exc:
            raise UsageError(f"{args.write}: cannot write: {exc.strerror}") from None
        with pcap:
            loop = Loop()
            loop.install_signal_handlers()  # `docker compose stop tap` ends the file cleanly

            def on_frame(frame: bytes, now: float) -> bool:
                nonlocal written
                if args.count is None or written < args.count:
                    pcap.write(frame)
                    written += 1
                if args.count is not None and written >= args.count:
                    loop.stop()
                return False  # no timers to re-arm

            loop.add_link(link, on_frame)
            log.info("listening", iface=args.iface, file=str(args.write))
            until = loop.clock() + args.duration if args.duration else float("inf")
            loop.run(until=until)
    log.info("done", frames=written, file=str(args.write))
    return 0
