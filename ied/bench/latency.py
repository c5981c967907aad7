"""Publisher-to-subscriber latency over veth between two lab namespaces, against a bare
AF_PACKET echo measured in the same run, like with like:

- echo round trip: send the 121-byte bench frame, the peer process sends it back unchanged,
  receive it;
- GOOSE round trip: our GoosePublisher makes a state change and sends it, the peer's
  GooseSubscriber accepts it and its GoosePublisher republishes the values as a new state on
  its own stream, our GooseSubscriber accepts that;
- codec-only round trip, the floor: each end only encodes and decodes with our codec (the C
  fast path), no publisher or subscriber state: the least work a GOOSE hop driven from Python
  can do, so the state machines' share is the difference to the GOOSE round trip.

All cross the same bridge twice between the same two processes, which wait in the same
blocking recv(); the difference is our codec and state machines, twice on each side. Rounds
of the kinds alternate in batches, so machine load hits all alike; an idle gap between
rounds makes each one a sporadic event, as a trip is (the processes sleep in recv).
"""

from __future__ import annotations

import math
import os
import shutil
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field

from ied.bench.codec import DST, bench_pdu
from ied.bench.echo import (
    CODEC_APPID,
    CODEC_REPLY_APPID,
    ECHO_APPID,
    MEASURER_STREAM,
    PEER_STREAM,
)
from ied.bench.figures import Figure, Timing, time_call
from ied.config_paths import CHECKOUT
from ied.errors import LinkFailure
from ied.fleet.lab import Lab
from ied.goose.pdu import decode_frame, encode_frame
from ied.goose.publisher import GoosePublisher
from ied.goose.subscriber import GooseSubscriber
from ied.link.raw import RawLink
from ied.runtime.child_output import LineReader, has_event
from ied.runtime.heap import settle_heap
from ied.supervision import Kind

ANSWER_TIMEOUT = 2.0  # s for the peer to answer one round
READY_TIMEOUT = 15.0  # s for the peer process to start
TARGET = 1.3


class BenchError(LinkFailure, RuntimeError):
    """The latency bench could not run (peer silent, lab failure): exit 3, like the lab."""


def percentile(samples: list[float], q: float) -> float:
    """The q-th percentile (0..100) by nearest rank: the smallest sample with at least q% of
    the samples at or below it."""
    ordered = sorted(samples)
    rank = max(1, math.ceil(q / 100 * len(ordered)))
    return ordered[rank - 1]


@dataclass
class Samples:
    """Round trips in us; for the GOOSE ones also the time our own end spent in
    publisher.change() (publish) and in the subscriber.receive() that accepted (accept)."""

    echo: list[float] = field(default_factory=list)
    goose: list[float] = field(default_factory=list)
    codec: list[float] = field(default_factory=list)
    publish: list[float] = field(default_factory=list)
    accept: list[float] = field(default_factory=list)


class _Rounds:
    """The measuring end: one RawLink in the lab, our publisher and subscriber."""

    def __init__(self, link: RawLink) -> None:
        self.link = link
        self.echo_frame = encode_frame(bench_pdu(), DST, link.mac, ECHO_APPID)
        self.echo_appid = self.echo_frame[14:16]
        self.codec_reply_appid = CODEC_REPLY_APPID.to_bytes(2, "big")
        self.bench_pdu = bench_pdu()
        self.publisher = GoosePublisher(MEASURER_STREAM, link.mac)
        self.subscriber = GooseSubscriber([PEER_STREAM])
        self.values = bench_pdu().all_data

    def _recv(self) -> bytes:
        frame = self.link.recv(ANSWER_TIMEOUT)
        if frame is None:
            raise BenchError(f"the echo peer did not answer within {ANSWER_TIMEOUT:g} s")
        return frame

    def echo(self) -> float:
        """One bare echo round trip, us."""
        start = time.perf_counter_ns()
        self.link.send(self.echo_frame)
        while self._recv()[14:16] != self.echo_appid:
            pass
        return (time.perf_counter_ns() - start) / 1000

    def codec(self) -> float:
        """One codec-only round trip, us: encode, the peer decodes and encodes, decode."""
        start = time.perf_counter_ns()
        self.link.send(encode_frame(self.bench_pdu, DST, self.link.mac, CODEC_APPID))
        while (frame := self._recv())[14:16] != self.codec_reply_appid:
            pass
        decode_frame(frame)
        return (time.perf_counter_ns() - start) / 1000

    def goose(self, samples: Samples) -> None:
        """One GOOSE state change out and the peer's republished state back."""
        start = time.perf_counter_ns()
        frame = self.publisher.change(self.values, time.monotonic(), time.time())
        published = time.perf_counter_ns()
        self.link.send(frame)
        while True:
            frame = self._recv()
            received = time.perf_counter_ns()
            events = self.subscriber.receive(frame, time.monotonic())
            if any(e.kind == Kind.ACCEPTED for e in events):
                end = time.perf_counter_ns()
                samples.goose.append((end - start) / 1000)
                samples.publish.append((published - start) / 1000)
                samples.accept.append((end - received) / 1000)
                return


def measure(rounds: int, gap: float, batch: int = 50,
            progress: Callable[[str], None] = lambda _: None) -> Samples:
    """`rounds` round trips of each kind, in a lab made for it."""
    with Lab("bench") as lab:
        here, there = lab.add_host("meas"), lab.add_host("echo")
        peer = there.popen([sys.executable, "-m", "ied.bench.echo", "--iface", there.iface],
                           cwd=CHECKOUT, stdout=subprocess.PIPE,
                           stderr=subprocess.DEVNULL)
        LineReader(peer.stdout, "echo peer").expect(has_event("ready"), READY_TIMEOUT)
        measurer = _Rounds(here.socket())
        for _ in range(20):  # warm-up: caches, the peer's first-frame paths
            measurer.echo()
            measurer.codec()
            measurer.goose(Samples())
        settle_heap()
        samples = Samples()

        def echo_round() -> None:
            samples.echo.append(measurer.echo())

        def codec_round() -> None:
            samples.codec.append(measurer.codec())

        kinds = [(echo_round, samples.echo), (codec_round, samples.codec),
                 (lambda: measurer.goose(samples), samples.goose)]
        report_every = max(batch, rounds // 5)
        while len(samples.goose) < rounds:
            for run, done in kinds:
                for _ in range(min(batch, rounds - len(done))):
                    run()
                    time.sleep(gap)  # pacing: each round a sporadic event
            kinds.append(kinds.pop(0))
            if len(samples.goose) % report_every < batch or len(samples.goose) == rounds:
                progress(f"latency: {len(samples.goose)}/{rounds} rounds of each")
        return samples


NAMES = ("GOOSE round trip p50", "GOOSE round trip p99")
FLOOR_NAMES = ("GOOSE codec-only round trip (floor) p50", "GOOSE codec-only round trip (floor) p99")


def hop_cost(quick: bool) -> Timing:
    """CPU time of one GOOSE hop in-process, no I/O: GoosePublisher.change() of the bench
    message and GooseSubscriber.receive() of the frame; a round trip makes two hops."""
    publisher = GoosePublisher(MEASURER_STREAM, bytes.fromhex("020000000099"))
    subscriber = GooseSubscriber([MEASURER_STREAM])
    values = bench_pdu().all_data

    def hop() -> object:
        now = time.monotonic()
        return subscriber.receive(publisher.change(values, now, time.time()), now)

    return time_call(hop, 0.01 if quick else 0.2, 3 if quick else 7)


def figures(samples: Samples, gap: float, hop: Timing) -> list[Figure]:
    """p50 and p99 of the GOOSE round trips against the echo's, each with the 1.3x target;
    then the codec-only floor against the same echo, which no GOOSE stack in a Python process
    can beat: if the floor misses 1.3x, so must any stack."""
    echo, goose, codec = samples.echo, samples.goose, samples.codec
    detail = (f"{len(goose)} GOOSE and {len(echo)} echo rounds, alternating batches, "
              f"{gap * 1000:g} ms idle between rounds, 121-byte frames over veth+bridge between "
              "two namespaces; round trip = send -> peer process -> back, blocking recv on "
              f"both ends; means: echo {statistics.fmean(echo):.1f} us, "
              f"GOOSE {statistics.fmean(goose):.1f} us; medians of our end's share of a GOOSE "
              f"round trip: publisher.change {statistics.median(samples.publish):.1f} us, "
              f"accepting subscriber.receive {statistics.median(samples.accept):.1f} us; "
              "the same hop (change + receive) in a hot in-process loop, no I/O: "
              f"{hop.text()}")
    floor_detail = (f"{len(codec)} codec-only rounds in the same batches: each end only "
                    "encodes (encode_frame) and decodes (decode_frame) the bench frame with our "
                    "codec's C fast path, no publisher or subscriber state; the least a GOOSE "
                    f"hop driven from Python can do; mean {statistics.fmean(codec):.1f} us")
    out = []
    for name, q in zip(NAMES, (50, 99), strict=True):
        ours, ref = percentile(goose, q), percentile(echo, q)
        out.append(Figure(
            name=name, value=ours, unit="us", reference=f"bare AF_PACKET echo round trip p{q}",
            reference_value=ref, ratio=ours / ref, target=f"<= {TARGET:g}x the echo",
            met=ours / ref <= TARGET, detail=detail))
    for name, q in zip(FLOOR_NAMES, (50, 99), strict=True):
        floor, ref = percentile(codec, q), percentile(echo, q)
        out.append(Figure(
            name=name, value=floor, unit="us", reference=f"bare AF_PACKET echo round trip p{q}",
            reference_value=ref, ratio=floor / ref, detail=floor_detail))
    return out


def why_no_lab() -> str:
    """Why lab namespaces cannot be built on this host; empty when they can."""
    if os.geteuid() != 0:
        return "needs root to build the lab namespaces"
    if shutil.which("ip") is None:
        return "needs iproute2 (ip)"
    return ""


def run(quick: bool, progress: Callable[[str], None] = lambda _: None) -> list[Figure]:
    rounds, gap = (300, 0.0005) if quick else (3000, 0.001)
    if why := why_no_lab():
        return [Figure(name, None, "us", "bare AF_PACKET echo round trip",
                       target=f"<= {TARGET:g}x the echo", detail=f"not measured: {why}")
                for name in NAMES + FLOOR_NAMES]
    return figures(measure(rounds, gap, progress=progress), gap, hop_cost(quick))
