"""A libiec61850 GOOSE peer for the interop tests, run inside a lab namespace.

    libiec61850_peer.py subscribe --iface eth0 --gocbref REF --appid 0x1000
    libiec61850_peer.py publish --iface eth0 --gocbref REF --appid 0x1001 --changes 3 ...
    libiec61850_peer.py publish ... --relay-status picked-up   # a relay's dsStatus instead

It speaks JSON lines on stdout: {"event": "ready"} once its socket is bound, then one
{"event": "frame", ...} per message its subscriber delivered, or one {"event": "sent", ...}
per message it published. Values use the shapes of `ied.render.data_json`, except that
utc-time is milliseconds since the epoch (what libiec61850 gives).

libiec61850 traps handled here: the receiver binds its socket in the first tick, so frames
sent before that are lost (one tick before "ready"); a listener handler must not be freed by
Python after the receiver freed it (thisown = 0); SWIG prints warnings on stdout, so the
JSON lines get stdout to themselves and everything else written to fd 1 goes to stderr.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import sys
import time
from collections.abc import Callable
from typing import Any

import pyiec61850.pyiec61850 as iec

IDLE_SLEEP = 0.0002  # s between ticks of the threadless receiver when nothing arrived


_OUT = sys.stdout  # replaced in main() by a private copy of fd 1


def emit(record: dict[str, Any]) -> None:
    _OUT.write(json.dumps(record) + "\n")
    _OUT.flush()


def claim_stdout() -> None:
    """The JSON lines get fd 1 to themselves; C-level printf (SWIG, libiec61850 debug) now
    lands on stderr. The SV peer (libiec61850_sv_peer.py) shares this and the helpers below."""
    global _OUT
    _OUT = os.fdopen(os.dup(1), "w")
    os.dup2(2, 1)


def stop_on_sigterm() -> Callable[[], bool]:
    """A predicate that turns true once SIGTERM arrived."""
    stopped = False

    def on_signal(*_: object) -> None:
        nonlocal stopped
        stopped = True

    signal.signal(signal.SIGTERM, on_signal)
    return lambda: stopped


def comm_parameters(args: argparse.Namespace) -> Any:
    """libiec61850's CommParameters from --appid, --vlan-id, --vlan-priority and --dst."""
    params = iec.CommParameters()
    params.appId = args.appid
    params.vlanId = args.vlan_id or 0
    params.vlanPriority = args.vlan_priority
    iec.CommParameters_setDstAddress(params, *bytes.fromhex(args.dst.replace(":", "")))
    return params


def mms_json(value: Any) -> dict[str, Any]:
    """One received MmsValue in the ied JSON shape."""
    kind = iec.MmsValue_getType(value)
    if kind == iec.MMS_BOOLEAN:
        return {"type": "boolean", "value": bool(iec.MmsValue_getBoolean(value))}
    if kind == iec.MMS_INTEGER:
        return {"type": "integer", "value": iec.MmsValue_toInt64(value)}
    if kind == iec.MMS_UNSIGNED:
        return {"type": "unsigned", "value": iec.MmsValue_toUint32(value)}
    if kind == iec.MMS_FLOAT:
        # The encoded size is the only width libiec61850 exposes: 7 octets float32, 11 float64.
        if iec.MmsValue_getMaxEncodedSize(value) > 7:
            return {"type": "float64", "value": iec.MmsValue_toDouble(value)}
        return {"type": "float32", "value": iec.MmsValue_toFloat(value)}
    if kind == iec.MMS_VISIBLE_STRING:
        return {"type": "visible-string", "value": iec.MmsValue_toString(value)}
    if kind == iec.MMS_OCTET_STRING:
        octets = bytes(iec.MmsValue_getOctetStringOctet(value, i)
                       for i in range(iec.MmsValue_getOctetStringSize(value)))
        return {"type": "octet-string", "value": octets.hex()}
    if kind == iec.MMS_BIT_STRING:
        bits = "".join("1" if iec.MmsValue_getBitStringBit(value, i) else "0"
                       for i in range(iec.MmsValue_getBitStringSize(value)))
        return {"type": "bit-string", "value": bits}
    if kind == iec.MMS_UTC_TIME:
        return {"type": "utc-time", "value": iec.MmsValue_getUtcTimeInMs(value)}
    if kind == iec.MMS_STRUCTURE:
        members = [mms_json(iec.MmsValue_getElement(value, i))
                   for i in range(iec.MmsValue_getArraySize(value))]
        return {"type": "structure", "value": members}
    return {"type": f"mms-type-{kind}", "value": None}


class _Listener(iec.GooseHandler):
    """SWIG director: libiec61850 calls trigger() from inside GooseReceiver_tick."""

    def trigger(self) -> None:
        sub = self._libiec61850_goose_subscriber
        values = iec.GooseSubscriber_getDataSetValues(sub)
        count = iec.MmsValue_getArraySize(values) if values else 0
        emit({
            "event": "frame",
            "gocbRef": iec.GooseSubscriber_getGoCbRef(sub),
            "datSet": iec.GooseSubscriber_getDataSet(sub),
            "goID": iec.GooseSubscriber_getGoId(sub),
            "appid": iec.GooseSubscriber_getAppId(sub),
            "stNum": iec.GooseSubscriber_getStNum(sub),
            "sqNum": iec.GooseSubscriber_getSqNum(sub),
            "confRev": iec.GooseSubscriber_getConfRev(sub),
            "timeAllowedtoLive": iec.GooseSubscriber_getTimeAllowedToLive(sub),
            "t_ms": iec.GooseSubscriber_getTimestamp(sub),
            "test": bool(iec.GooseSubscriber_isTest(sub)),
            "ndsCom": bool(iec.GooseSubscriber_needsCommission(sub)),
            "valid": bool(iec.GooseSubscriber_isValid(sub)),
            "parseError": iec.GooseSubscriber_getParseError(sub),
            "values": [mms_json(iec.MmsValue_getElement(values, i)) for i in range(count)],
        })


def subscribe(args: argparse.Namespace) -> int:
    stopped = stop_on_sigterm()
    receiver = iec.GooseReceiver_create()
    iec.GooseReceiver_setInterfaceId(receiver, args.iface)
    # dataSetValues None: libiec61850 builds the data set from each frame it receives.
    sub = iec.GooseSubscriber_create(args.gocbref, None)
    iec.GooseSubscriber_setAppId(sub, args.appid)
    handler = _Listener()
    bridge = iec.GooseSubscriberForPython()
    bridge.setLibiec61850GooseSubscriber(sub)
    bridge.setEventHandler(handler)
    bridge.subscribe()
    iec.GooseReceiver_addSubscriber(receiver, sub)
    if not iec.GooseReceiver_startThreadless(receiver):
        print(f"libiec61850 receiver cannot open {args.iface}", file=sys.stderr)
        return 3
    iec.GooseReceiver_tick(receiver)  # binds the socket; frames before this are lost
    emit({"event": "ready"})
    try:
        while not stopped():
            if not iec.GooseReceiver_tick(receiver):
                time.sleep(IDLE_SLEEP)
    finally:
        bridge.deleteEventHandler()
        iec.GooseReceiver_stopThreadless(receiver)
        iec.GooseReceiver_destroy(receiver)  # frees the subscriber and the handler
        handler.thisown = 0
    return 0


def _state_values(change: int) -> list[tuple[Any, dict[str, Any]]]:
    """The data set of state change `change`: (MmsValue, expected JSON) per member."""
    bits = format(0b1010 ^ change, "04b")
    octets = bytes((change, 0xA5, 0xFF))
    utc_ms = 1_700_000_000_250 + change * 1000
    bit_string = iec.MmsValue_newBitString(len(bits))
    for i, bit in enumerate(bits):
        iec.MmsValue_setBitStringBit(bit_string, i, bit == "1")
    octet_string = iec.MmsValue_newOctetString(len(octets), len(octets))
    for i, octet in enumerate(octets):
        iec.MmsValue_setOctetStringOctet(octet_string, i, octet)
    return [
        (iec.MmsValue_newBoolean(change % 2 == 0), {"type": "boolean", "value": change % 2 == 0}),
        (iec.MmsValue_newIntegerFromInt32(-1000 + change), {"type": "integer",
                                                            "value": -1000 + change}),
        (iec.MmsValue_newUnsignedFromUint32(70000 + change), {"type": "unsigned",
                                                              "value": 70000 + change}),
        (iec.MmsValue_newFloat(0.5 + change), {"type": "float32", "value": 0.5 + change}),
        (iec.MmsValue_newDouble(0.1 * change), {"type": "float64", "value": 0.1 * change}),
        (iec.MmsValue_newVisibleString(f"state{change}"), {"type": "visible-string",
                                                           "value": f"state{change}"}),
        (octet_string, {"type": "octet-string", "value": octets.hex()}),
        (bit_string, {"type": "bit-string", "value": bits}),
        (iec.MmsValue_newUtcTimeByMsTime(utc_ms), {"type": "utc-time", "value": utc_ms}),
    ]


def _relay_status(picked_up: bool) -> list[tuple[Any, dict[str, Any]]]:
    """A relay's status data set (dsStatus of the SCD): pickup, direction, trip, active
    group, health (1: ok)."""
    return [
        (iec.MmsValue_newBoolean(picked_up), {"type": "boolean", "value": picked_up}),
        (iec.MmsValue_newIntegerFromInt32(1 if picked_up else 0),
         {"type": "integer", "value": 1 if picked_up else 0}),
        (iec.MmsValue_newBoolean(False), {"type": "boolean", "value": False}),
        (iec.MmsValue_newIntegerFromInt32(1), {"type": "integer", "value": 1}),
        (iec.MmsValue_newIntegerFromInt32(1), {"type": "integer", "value": 1}),
    ]


def publish(args: argparse.Namespace) -> int:
    params = comm_parameters(args)
    publisher = iec.GoosePublisher_createEx(params, args.iface, args.vlan_id is not None)
    if not publisher:
        print(f"libiec61850 publisher cannot open {args.iface}", file=sys.stderr)
        return 3
    iec.GoosePublisher_setGoCbRef(publisher, args.gocbref)
    iec.GoosePublisher_setDataSetRef(publisher, args.datset)
    iec.GoosePublisher_setGoID(publisher, args.goid)
    iec.GoosePublisher_setConfRev(publisher, args.conf_rev)
    iec.GoosePublisher_setTimeAllowedToLive(publisher, args.tal)
    iec.GoosePublisher_setSimulation(publisher, args.simulation)
    emit({"event": "ready"})
    st_num, sq_num = 1, 0  # libiec61850 starts at stNum 1, sqNum 0
    try:
        for change in range(args.changes):
            members = (_state_values(change) if args.relay_status is None
                       else _relay_status(args.relay_status == "picked-up"))
            data_set = iec.LinkedList_create()
            for value, _ in members:
                iec.LinkedList_add(data_set, value)
            if change:
                iec.GoosePublisher_increaseStNum(publisher)
                st_num, sq_num = st_num + 1, 0
            for _ in range(1 + args.repeats):
                if iec.GoosePublisher_publish(publisher, data_set) != 0:
                    print("GoosePublisher_publish failed", file=sys.stderr)
                    return 1
                emit({"event": "sent", "stNum": st_num, "sqNum": sq_num,
                      "values": [expected for _, expected in members]})
                sq_num += 1
                time.sleep(args.interval / 1000.0)  # pacing, like a retransmission schedule
            iec.LinkedList_destroyDeep_MmsValueDelete(data_set)
    finally:
        iec.GoosePublisher_destroy(publisher)
    return 0


def main() -> int:
    claim_stdout()
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="mode", required=True)
    for mode in ("subscribe", "publish"):
        p = sub.add_parser(mode)
        p.add_argument("--iface", required=True)
        p.add_argument("--gocbref", required=True)
        p.add_argument("--appid", type=lambda t: int(t, 0), required=True)
    p = sub.choices["publish"]
    p.add_argument("--datset", required=True)
    p.add_argument("--goid", required=True)
    p.add_argument("--dst", default="01:0c:cd:01:00:02")
    p.add_argument("--conf-rev", type=int, default=1)
    p.add_argument("--tal", type=int, default=2000, help="timeAllowedtoLive, ms")
    p.add_argument("--vlan-id", type=lambda t: int(t, 0), default=None)
    p.add_argument("--vlan-priority", type=int, default=4)
    p.add_argument("--simulation", action="store_true")
    p.add_argument("--changes", type=int, default=3)
    p.add_argument("--repeats", type=int, default=2, help="retransmissions per state")
    p.add_argument("--interval", type=float, default=5.0, help="ms between frames")
    p.add_argument("--relay-status", choices=("picked-up", "quiet"), default=None,
                   help="publish a relay's five-member status data set instead")
    args = parser.parse_args()
    return subscribe(args) if args.mode == "subscribe" else publish(args)


if __name__ == "__main__":
    sys.exit(main())
