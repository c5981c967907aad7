"""The fleet bench's floor: the least a relay process can do with its merging unit's
stream. `python -m ied.bench.floor_receiver --iface eth0` receives every frame on our ring
and decodes SV frames with the C codec, nothing else. Prints {"event": "ready"} once its
socket is open and, on SIGTERM, {"event": "done", "frames": N}."""

from __future__ import annotations

import argparse
import json
import signal
import sys

from ied.link.raw import RawLink
from ied.runtime.heap import settle_heap
from ied.sv.pdu import decode_frame_fast


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--iface", required=True)
    args = parser.parse_args()
    frames = 0
    running = True

    def stop(*_: object) -> None:
        nonlocal running
        running = False

    signal.signal(signal.SIGTERM, stop)
    with RawLink(args.iface) as link:
        print(json.dumps({"event": "ready"}), flush=True)
        settle_heap()
        while running:
            frame = link.recv(0.2)
            if frame is not None:
                decode_frame_fast(frame)
                frames += 1
    print(json.dumps({"event": "done", "frames": frames}), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
