"""`ied subscribe`: receive and supervise GOOSE streams on an interface.

With --scl, the file's GOOSE control blocks that pass the filters are the streams, checked
against their datSet, confRev and entry count, and every accepted value is named by its
data set ("ref", "fc"; "scl" says which control block). A stream that is not in the file,
or without SCL every stream, is learned from its first frame that passes the filters: its
datSet, confRev and numDatSetEntries become the expectation every later frame is checked
against, and its records carry "scl": null. With `--keys`, a stream the key file lists
accepts only frames with a valid IEC 62351-6 tag (ied.security.streams); the others are
rejected with their `auth-*` reason.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from ied.commands.common import (
    add_iface_args,
    emit,
    int_arg,
    load_keys,
    mac_arg,
    open_link,
    scl_names,
)
from ied.errors import UsageError
from ied.ethernet import HEADER_LEN
from ied.goose.pdu import GooseFrame, decode_frame
from ied.goose.stream import GooseStreamConfig
from ied.goose.subscriber import GooseSubscriber
from ied.render import goose_json
from ied.runtime.logging import configure, get_logger
from ied.runtime.loop import Loop
from ied.security.streams import requiring
from ied.supervision import Kind, Reason, WireEvent


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("subscribe", help="receive and supervise GOOSE streams")
    add_iface_args(p, keys=True)
    p.add_argument("--appid", type=int_arg, default=None)
    p.add_argument("--gocbref", default=None)
    p.add_argument("--dst", type=mac_arg, default=None)
    p.add_argument("--simulation", action="store_true", help="accept simulation frames")
    p.add_argument("--json", action="store_true", help="JSON lines (the only output format)")
    p.add_argument("--count", type=int, default=None, help="stop after N accepted messages")
    p.add_argument("--duration", type=float, default=None, help="stop after S seconds")
    p.add_argument("--scl", type=Path, default=None,
                   help="SCD/CID: subscribe to its GOOSE control blocks, name every value")
    p.set_defaults(func=run)


def _event_json(event: WireEvent) -> dict[str, object]:
    return {"event": event.kind, "reason": event.reason, "stream": event.stream,
            "detail": event.detail or None}


def run(args: argparse.Namespace) -> int:
    if args.count is not None and args.count < 1:
        raise UsageError("--count must be at least 1")
    names = scl_names(args.scl)
    keys = load_keys(args)
    configure()
    log = get_logger(command="subscribe")
    subscriber = GooseSubscriber([], simulation_mode=args.simulation, keys=keys)

    def passes(appid: int, gocb_ref: str, dst: bytes | None) -> bool:
        return ((args.appid is None or appid == args.appid)
                and (args.gocbref is None or gocb_ref == args.gocbref)
                and (args.dst is None or dst == args.dst))

    for stream in names.goose_streams if names is not None else ():
        if passes(stream.appid, stream.gocb_ref, stream.dst_mac):
            subscriber.add_stream(requiring(stream, keys))
    accepted = 0
    loop = Loop()
    loop.install_signal_handlers()

    def wanted(frame: GooseFrame) -> bool:
        return passes(frame.header.appid, frame.pdu.gocb_ref, frame.header.dst)

    def learn(frame: bytes) -> None:
        """Add a stream on its first frame, if it passes the filters and decodes."""
        try:
            decoded = decode_frame(frame)
        except ValueError:
            return  # the subscriber reports the reason
        if wanted(decoded) and decoded.header.length >= HEADER_LEN:
            h, pdu = decoded.header, decoded.pdu
            subscriber.add_stream(requiring(GooseStreamConfig(
                dst_mac=h.dst or b"", appid=h.appid, gocb_ref=pdu.gocb_ref,
                dat_set=pdu.dat_set, conf_rev=pdu.conf_rev, go_id=pdu.go_id,
                vlan_id=h.vlan_id, num_entries=pdu.num_dat_set_entries,
            ), keys))
            log.info("stream learned", gocbRef=pdu.gocb_ref, appid=h.appid)

    def report(events: list[WireEvent]) -> None:
        nonlocal accepted
        for event in events:
            if args.count is not None and accepted >= args.count:
                return  # done: frames still waiting in the same wake-up are not reported
            if event.kind == Kind.ACCEPTED:
                accepted += 1
                record = goose_json(accepted, event.message)  # type: ignore[arg-type]
                record.update(event=Kind.ACCEPTED, reason=event.reason)
                emit(names.name(record) if names is not None else record)
                if args.count is not None and accepted >= args.count:
                    loop.stop()
            elif event.reason != Reason.NOT_SUBSCRIBED:
                emit(_event_json(event))

    def on_frame(frame: bytes, now: float) -> None:
        utc = time.time()  # what a tag's key is valid by
        events = subscriber.receive(frame, now, utc)
        if events and events[0].reason == Reason.NOT_SUBSCRIBED:
            learn(frame)
            events = subscriber.receive(frame, now, utc)
        report(events)

    link = open_link(args)
    loop.add_link(link, on_frame)
    loop.add_timer(subscriber, lambda now: report(subscriber.poll(now)))
    log.info("listening", iface=args.iface)
    try:
        until = loop.clock() + args.duration if args.duration else float("inf")
        loop.run(until=until)
    finally:
        link.close()
    log.info("done", accepted=accepted, counts=subscriber.counts)
    return 0
