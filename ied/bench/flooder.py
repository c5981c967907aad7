"""A GOOSE flood from inside a lab namespace, the hostile host of the flood bench and test:
`python -m ied.bench.flooder --iface eth0 --rate 50000 --seconds 5 FRAME_HEX...`.

The frames given (hex) are sent in turn, again and again, at `--rate` frames/s, in batches
of one sendmmsg where C runs (a loop of send() otherwise). Pacing is per batch; a sender
the host held up catches up at once (a flood may come in bursts), by at most CATCH_UP. At the
end (or on SIGTERM) prints {"event": "flooded", "frames": N, "seconds": S}, the rate as
measured at the sender.
"""

from __future__ import annotations

import argparse
import json
import signal
import sys
import time

from ied.link.raw import RawLink

BATCH = 64  # frames per sendmmsg: 1.3 ms of a 50,000/s flood
CATCH_UP = 0.1  # seconds of frames a held-up sender sends late, at most


def flood(link: RawLink, frames: list[bytes], rate: float, seconds: float,
          running: list[bool]) -> tuple[int, float]:
    """Send `frames` round-robin at `rate` for `seconds` (or until running[0] is False);
    the number sent and the seconds it took."""
    batch = (frames * (BATCH // len(frames) + 1))[:BATCH]
    period = BATCH / rate
    sent = 0
    start = time.monotonic()
    due = start
    while running[0]:
        now = time.monotonic()
        if now - start >= seconds:
            break
        if due > now:
            time.sleep(due - now)
        link.send_all(batch)
        sent += BATCH
        due = max(due + period, time.monotonic() - CATCH_UP)
    return sent, time.monotonic() - start


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--iface", required=True)
    parser.add_argument("--rate", type=float, default=50_000.0, help="frames/s")
    parser.add_argument("--seconds", type=float, default=5.0)
    parser.add_argument("frames", nargs="+", help="the frames to send, in hex")
    args = parser.parse_args()
    running = [True]

    def stop(*_: object) -> None:
        running[0] = False

    signal.signal(signal.SIGTERM, stop)
    frames = [bytes.fromhex(text) for text in args.frames]
    with RawLink(args.iface, ethertypes=(0x88B8,)) as link:
        sent, seconds = flood(link, frames, args.rate, args.seconds, running)
    print(json.dumps({"event": "flooded", "frames": sent, "seconds": round(seconds, 6)}),
          flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
