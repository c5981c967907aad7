"""A libiec61850 Sampled Values peer for the interop tests, run inside a lab namespace.

    libiec61850_sv_peer.py subscribe --iface eth0 --appid 0x4001 [--count N]
    libiec61850_sv_peer.py publish --iface eth0 --appid 0x4001 --dst MAC --sv-id ID ...

JSON lines on stdout: {"event": "ready"} once its socket is bound, then one
{"event": "sample", "svID", "smpCnt", "confRev", "smpRate", "samples": [[INT32, quality],
...]} per ASDU its subscriber delivered (`--count` of them, then it exits), or one
{"event": "sent", "smpCnt"} per ASDU it published. Channels are INT32 + Quality pairs, as
9-2LE and the project's merging units lay them out. Output, signals and link parameters
are handled as in libiec61850_peer.py, whose helpers this uses.
"""

from __future__ import annotations

import argparse
import sys
import time

import pyiec61850.pyiec61850 as iec
from libiec61850_peer import claim_stdout, comm_parameters, emit, stop_on_sigterm

IDLE_SLEEP = 0.0002


class _Listener(iec.SVHandler):
    """SWIG director: libiec61850 calls trigger() from inside SVReceiver_tick."""

    def __init__(self, wanted: int) -> None:
        super().__init__()
        self.wanted = wanted
        self.seen = 0

    def trigger(self) -> None:
        asdu = self._libiec61850_sv_asdu
        size = iec.SVSubscriber_ASDU_getDataSize(asdu)
        emit({
            "event": "sample",
            "svID": iec.SVSubscriber_ASDU_getSvId(asdu),
            "smpCnt": iec.SVSubscriber_ASDU_getSmpCnt(asdu),
            "confRev": iec.SVSubscriber_ASDU_getConfRev(asdu),
            "smpRate": (iec.SVSubscriber_ASDU_getSmpRate(asdu)
                        if iec.SVSubscriber_ASDU_hasSmpRate(asdu) else None),
            "samples": [[iec.SVSubscriber_ASDU_getINT32(asdu, at),
                         int(iec.SVSubscriber_ASDU_getINT32U(asdu, at + 4))]
                        for at in range(0, size - 7, 8)],
        })
        self.seen += 1


def subscribe(args: argparse.Namespace) -> int:
    receiver = iec.SVReceiver_create()
    iec.SVReceiver_setInterfaceId(receiver, args.iface)
    sub = iec.SVSubscriber_create(None, args.appid)
    handler = _Listener(args.count)
    bridge = iec.SVSubscriberForPython()
    bridge.setLibiec61850SVSubscriber(sub)
    bridge.setEventHandler(handler)
    bridge.subscribe()
    iec.SVReceiver_addSubscriber(receiver, sub)
    if not iec.SVReceiver_startThreadless(receiver):
        print(f"libiec61850 SV receiver cannot open {args.iface}", file=sys.stderr)
        return 3
    iec.SVReceiver_tick(receiver)  # binds the socket
    emit({"event": "ready"})
    try:
        while handler.seen < args.count:
            if not iec.SVReceiver_tick(receiver):
                time.sleep(IDLE_SLEEP)
    finally:
        bridge.deleteEventHandler()
        iec.SVReceiver_stopThreadless(receiver)
        iec.SVReceiver_destroy(receiver)
        handler.thisown = 0
    return 0


def publish(args: argparse.Namespace) -> int:
    stopped = stop_on_sigterm()
    params = comm_parameters(args)
    publisher = iec.SVPublisher_createEx(params, args.iface, args.vlan_id is not None)
    if not publisher:
        print(f"libiec61850 SV publisher cannot open {args.iface}", file=sys.stderr)
        return 3
    asdu = iec.SVPublisher_addASDU(publisher, args.sv_id, None, args.conf_rev)
    slots = [(iec.SVPublisher_ASDU_addINT32(asdu), iec.SVPublisher_ASDU_addQuality(asdu))
             for _ in range(args.channels)]
    iec.SVPublisher_ASDU_setSmpRate(asdu, args.smp_rate)
    iec.SVPublisher_setupComplete(publisher)
    value_at, _ = slots[args.channel]
    for _, quality_at in slots:  # good: the buffer is not zeroed for us
        iec.SVPublisher_ASDU_setQuality(asdu, quality_at, 0)
    emit({"event": "ready"})
    period = 1.0 / args.smp_rate
    due = time.monotonic()
    smp_cnt = 0
    try:
        while not stopped():
            iec.SVPublisher_ASDU_setINT32(asdu, value_at, args.milliamps)
            iec.SVPublisher_ASDU_setSmpCnt(asdu, smp_cnt)
            iec.SVPublisher_publish(publisher)
            smp_cnt = (smp_cnt + 1) % args.smp_rate
            due += period
            time.sleep(max(0.0, due - time.monotonic()))
    finally:
        iec.SVPublisher_destroy(publisher)
    return 0


def main() -> int:
    claim_stdout()
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="mode", required=True)
    for mode in ("subscribe", "publish"):
        p = sub.add_parser(mode)
        p.add_argument("--iface", required=True)
        p.add_argument("--appid", type=lambda t: int(t, 0), required=True)
    sub.choices["subscribe"].add_argument("--count", type=int, default=50)
    p = sub.choices["publish"]
    p.add_argument("--dst", required=True)
    p.add_argument("--sv-id", required=True)
    p.add_argument("--conf-rev", type=int, default=1)
    p.add_argument("--vlan-id", type=lambda t: int(t, 0), default=None)
    p.add_argument("--vlan-priority", type=int, default=4)
    p.add_argument("--smp-rate", type=int, default=1000)
    p.add_argument("--channels", type=int, required=True)
    p.add_argument("--channel", type=int, required=True, help="the channel that carries it")
    p.add_argument("--milliamps", type=int, required=True)
    args = parser.parse_args()
    return subscribe(args) if args.mode == "subscribe" else publish(args)


if __name__ == "__main__":
    sys.exit(main())
