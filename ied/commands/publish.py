"""`ied publish`: send GOOSE state changes with their retransmissions on an interface; with
`--keys`, signed (IEC 62351-6) with the key file's ring for `--gocbref`."""

from __future__ import annotations

import argparse
import time

from ied.commands.common import add_iface_args, emit, int_arg, load_keys, mac_arg, open_link
from ied.commands.values import parse_values, varied
from ied.errors import UsageError
from ied.goose.pdu import decode_frame
from ied.goose.publisher import GoosePublisher
from ied.goose.stream import GooseStreamConfig
from ied.render import goose_json
from ied.runtime.logging import configure, get_logger
from ied.runtime.loop import Loop
from ied.security.streams import signing_ring


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("publish", help="publish GOOSE state changes")
    add_iface_args(p, keys=True)
    p.add_argument("--dst", type=mac_arg, default=mac_arg("01-0C-CD-01-00-01"))
    p.add_argument("--appid", type=int_arg, default=0x1000)
    p.add_argument("--gocbref", default="IEDLD/LLN0$GO$gcb1")
    p.add_argument("--datset", default="IEDLD/LLN0$ds1")
    p.add_argument("--goid", default=None)
    p.add_argument("--conf-rev", type=int_arg, default=1)
    p.add_argument("--vlan-id", type=int_arg, default=None, help="omit for untagged frames")
    p.add_argument("--vlan-priority", type=int_arg, default=4)
    p.add_argument("--min-time", type=float, default=2.0, help="ms, first retransmission")
    p.add_argument("--max-time", type=float, default=1000.0, help="ms, heartbeat")
    p.add_argument("--simulation", action="store_true", help="S-bit and PDU simulation field")
    p.add_argument("--nds-com", action="store_true")
    p.add_argument("--values", default="bool:true", help="e.g. bool:true,int:5,float:0.5")
    p.add_argument("--vary", action="store_true",
                   help="change the values at each state change (toggle bools, step numbers)")
    p.add_argument("--count", type=int, default=1, help="number of state changes")
    p.add_argument("--change-every", type=float, default=1000.0, help="ms between changes")
    p.add_argument("--json", action="store_true", help="print every frame sent as JSON")
    p.set_defaults(func=run)


def _check(args: argparse.Namespace) -> GooseStreamConfig:
    if not 0 <= args.appid <= 0x3FFF:
        raise UsageError(f"APPID 0x{args.appid:04X} is outside the GOOSE range 0x0000-0x3FFF")
    if args.vlan_id is not None and not 0 <= args.vlan_id <= 0xFFF:
        raise UsageError(f"VLAN id {args.vlan_id} is outside 0-4095")
    if not 0 <= args.vlan_priority <= 7:
        raise UsageError(f"VLAN priority {args.vlan_priority} is outside 0-7")
    if not 0 < args.min_time <= args.max_time:
        raise UsageError("need 0 < --min-time <= --max-time")
    if args.count < 1 or args.change_every <= 0:
        raise UsageError("need --count >= 1 and --change-every > 0")
    return GooseStreamConfig(
        dst_mac=args.dst, appid=args.appid, gocb_ref=args.gocbref, dat_set=args.datset,
        conf_rev=args.conf_rev, go_id=args.goid, vlan_id=args.vlan_id,
        vlan_priority=args.vlan_priority, min_time=args.min_time / 1000.0,
        max_time=args.max_time / 1000.0,
    )


def run(args: argparse.Namespace) -> int:
    try:
        values = parse_values(args.values)
    except ValueError as exc:
        raise UsageError(f"--values {exc}") from None
    config = _check(args)
    keys = load_keys(args)
    if keys is not None and not keys.lists(config.gocb_ref):
        raise UsageError(f"{args.keys}: no keys for {config.gocb_ref}")
    configure()
    log = get_logger(command="publish", gocbRef=config.gocb_ref)
    link = open_link(args)
    publisher = GoosePublisher(config, link.mac, simulation=args.simulation,
                               nds_com=args.nds_com,
                               keys=signing_ring(config, keys))
    loop = Loop()
    loop.install_signal_handlers()
    interval = args.change_every / 1000.0
    sent = 0

    def send(frame: bytes) -> None:
        nonlocal sent
        link.send(frame)
        sent += 1
        if args.json:
            emit(goose_json(sent, decode_frame(frame)))

    class Changes:
        """Timer owner for the state changes, then for the end of the run one interval after
        the last one; the publisher owns the retransmissions. Every change is sent however
        late the host wakes the process: the end is counted from the last change made."""

        def __init__(self, start: float) -> None:
            self.done = 0
            self.start = start
            self.last = start

        def next_deadline(self) -> float:
            if self.done < args.count:
                return self.start + self.done * interval
            return self.last + interval

        def fire(self, now: float) -> None:
            if self.done == args.count:
                loop.stop()
                return
            new = varied(values, self.done) if args.vary else values
            send(publisher.change(new, now, time.time()))
            self.done += 1
            self.last = now

    start = loop.clock()
    changes = Changes(start)
    loop.add_timer(changes, changes.fire)
    loop.add_timer(publisher, lambda now: [send(f) for f in publisher.poll(now, time.time())])
    log.info("publishing", iface=args.iface, count=args.count)
    try:
        loop.run()
    finally:
        link.close()
    log.info("done", frames_sent=sent, state_changes=changes.done)
    return 0
