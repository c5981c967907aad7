"""The far end of the latency bench, run inside a lab namespace:
`python -m ied.bench.echo --iface eth0`.

Three kinds of frame come in on one socket, all the 121-byte bench frame:
- APPID ECHO_APPID: sent straight back, bytes unchanged (the bare AF_PACKET echo);
- APPID CODEC_APPID: decoded and encoded again by our codec alone, sent back on
  CODEC_REPLY_APPID (the least a GOOSE hop in a Python process can do);
- the measurer's GOOSE stream: through our GooseSubscriber, and each new state republished
  by our GoosePublisher on the peer's own stream (GOOSE subscriber -> republish);
- FLOOR_SV, an SV stream of one channel (the relay bench's floor): decoded by our codec, the
  value compared with FLOOR_PICKUP_MA, and a change of that verdict sent as a GOOSE of one
  boolean on FLOOR_STATUS, encoded by our codec alone: the least a relay can do between a
  sample and its trip frame.
All wait in the same blocking recv(), so the round trips differ only by our stack.
Prints {"event": "ready"} once the socket is open; SIGTERM ends it.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import replace

from ied.bench.codec import APPID, DST, bench_pdu
from ied.data import Data, UtcTime
from ied.goose.pdu import GoosePdu, decode_frame, encode_frame
from ied.goose.publisher import GoosePublisher
from ied.goose.stream import GooseStreamConfig
from ied.goose.subscriber import GooseSubscriber
from ied.link.raw import RawLink
from ied.runtime.heap import settle_heap
from ied.supervision import Kind, Reason
from ied.sv.pdu import decode_frame as decode_sv_frame
from ied.sv.stream import SvStreamConfig

ECHO_APPID = 0x3FF0
PEER_APPID = 0x0013  # the peer republishes on this APPID, same gocbRef and size
CODEC_APPID, CODEC_REPLY_APPID = 0x3FF1, 0x3FF2

FLOOR_SV = SvStreamConfig(dst_mac=bytes.fromhex("010ccd0401ff"), appid=0x4FF0,
                          sv_id="FLOOR/MU", num_channels=1)
FLOOR_STATUS = GooseStreamConfig(dst_mac=bytes.fromhex("010ccd0101fe"), appid=0x3FF3,
                                 gocb_ref="FLOOR/LLN0$GO$gcbTrip", dat_set="FLOOR/LLN0$dsTrip")
FLOOR_PICKUP_MA = 1000

MEASURER_STREAM = GooseStreamConfig(dst_mac=DST, appid=APPID, gocb_ref=bench_pdu().gocb_ref,
                                    dat_set=bench_pdu().dat_set, go_id=bench_pdu().go_id)
PEER_STREAM = replace(MEASURER_STREAM, appid=PEER_APPID)


def floor_status(tripped: bool, st_num: int) -> GoosePdu:
    """The floor relay's status: one boolean, a new stNum per verdict."""
    return GoosePdu(FLOOR_STATUS.gocb_ref, 100, FLOOR_STATUS.dat_set, UtcTime(0, 0), st_num, 0,
                    FLOOR_STATUS.conf_rev, (Data("boolean", tripped),))


def serve(link: RawLink) -> None:
    subscriber = GooseSubscriber([MEASURER_STREAM])
    publisher = GoosePublisher(PEER_STREAM, link.mac)
    echo_appid = ECHO_APPID.to_bytes(2, "big")
    codec_appid = CODEC_APPID.to_bytes(2, "big")
    floor_appid = FLOOR_SV.appid.to_bytes(2, "big")
    floor_tripped, floor_st = False, 0
    recv, send = link.recv, link.send
    settle_heap()
    while True:
        frame = recv()
        if frame is None:
            continue
        appid = frame[14:16]
        if appid == echo_appid:
            send(frame)
            continue
        if appid == codec_appid:
            decoded = decode_frame(frame)
            send(encode_frame(decoded.pdu, DST, link.mac, CODEC_REPLY_APPID))
            continue
        if appid == floor_appid:
            tripped = decode_sv_frame(frame).asdus[0].samples[0][0] > FLOOR_PICKUP_MA
            if tripped != floor_tripped:
                floor_tripped, floor_st = tripped, floor_st + 1
                send(encode_frame(floor_status(tripped, floor_st), FLOOR_STATUS.dst_mac,
                                  link.mac, FLOOR_STATUS.appid))
            continue
        now = time.monotonic()
        for event in subscriber.receive(frame, now):
            if event.kind == Kind.ACCEPTED and event.reason in (Reason.FIRST, Reason.NEW_STATE):
                pdu = event.message.pdu  # type: ignore[attr-defined]
                send(publisher.change(pdu.all_data, now, time.time()))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--iface", required=True)
    args = parser.parse_args()
    with RawLink(args.iface) as link:
        sys.stdout.write(json.dumps({"event": "ready", "mac": link.mac.hex(":")}) + "\n")
        sys.stdout.flush()
        serve(link)
    return 0


if __name__ == "__main__":
    sys.exit(main())
