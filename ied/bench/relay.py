"""Relay decision latency on the wire: from the frame that makes R12's trip possible to the
first trip GOOSE frame leaving R12, against a bare AF_PACKET echo in the same run.

R12 and its seven neighbours run as `ied relay` daemons in lab namespaces, configured from
the SCD and the derived settings. A measuring process stands in for the merging units:
it keeps R21's current above pickup, so R21 stays picked up; then, round after round, it
sends R12 one sample above pickup (the trigger: R12 picks up with its opposite adjacent
already picked up, rule 1) and times until R12's status GOOSE with trip set arrives; a
sample of zero current resets R12 before the next round. The echo reference is the same
measuring process sending a frame to `ied.bench.echo` in another namespace and back.
Both are round trips from the measurer's socket: like with like.
"""

from __future__ import annotations

import math
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from ied.bench.codec import bench_pdu
from ied.bench.echo import ECHO_APPID, FLOOR_PICKUP_MA, FLOOR_STATUS, FLOOR_SV
from ied.bench.figures import Figure
from ied.bench.latency import BenchError, percentile, why_no_lab
from ied.config_paths import CHECKOUT, GRID_DESCRIPTION, MICROGRID_SCD, RELAY_SETTINGS
from ied.fleet.lab import Host, Lab
from ied.fleet.run import wait_for_event
from ied.goose.pdu import decode_frame, encode_frame
from ied.protection.groups import SettingGroups
from ied.protection.settings import ProtectionSettings
from ied.relay.status import query
from ied.relay.wiring import RelayWiring, relay_wiring
from ied.runtime.child_output import LineReader, has_event
from ied.runtime.heap import settle_heap
from ied.runtime.log_events import RELAY_RUNNING
from ied.scl.loader import load
from ied.scl.resolve import resolve_ied
from ied.sv.publisher import SvPublisher

NEIGHBOURHOOD = ("R12", "R21", "R23", "R24", "R25", "R32", "R42", "R52")
ANSWER_TIMEOUT = 2.0
START_TIMEOUT = 60.0
P50_TARGET = 1.5       # x the echo
ECHO_DST = bytes.fromhex("010ccd0101ff")
P999_LIMIT_US = 1000.0
NAMES = ("relay decision p50", "relay decision p99", "relay decision p99.9")
FLOOR_NAMES = ("relay floor (decode, compare, encode) p50",
               "relay floor (decode, compare, encode) p99.9")
R12_TRIP_ENTRY = 2  # pickup, direction, trip, active group, health


class _Measurer:
    def __init__(self, lab: Lab, wirings: dict[str, RelayWiring],
                 pickups: dict[str, float], seal_in: float) -> None:
        host = lab.add_host("meas")
        lab.add_mdb(host, wirings["R12"].status.dst_mac)  # the switch lets R12's status here
        lab.add_mdb(host, ECHO_DST)  # and the echo back, to no daemon
        self.link = host.socket()
        self.wirings = wirings
        self.pickups = pickups
        streams = {w.measurement.stream.sv_id: w.measurement.stream for w in wirings.values()}
        self.mus = {sv_id: SvPublisher(s, self.link.mac) for sv_id, s in streams.items()}
        self.r12 = wirings["R12"]
        rate = self.r12.measurement.stream.smp_rate
        self.seal_in_samples = math.ceil(seal_in * rate)
        self.echo_frame = encode_frame(bench_pdu(), ECHO_DST, self.link.mac, ECHO_APPID)
        self.status_ref = self.r12.status.gocb_ref.encode()
        self.floor_mu = SvPublisher(FLOOR_SV, self.link.mac)
        self.floor_ref = FLOOR_STATUS.gocb_ref.encode()
        lab.add_mdb(host, FLOOR_STATUS.dst_mac)

    def samples(self, amps: dict[str, float]) -> list[bytes]:
        """One sample of every merging unit; R21 is always kept above its pickup."""
        amps = {"R21": 2 * self.pickups["R21"], **amps}
        frames = []
        for sv_id, mu in self.mus.items():
            values = [0] * mu.config.num_channels
            for name, w in self.wirings.items():
                if w.measurement.stream.sv_id == sv_id:
                    values[w.measurement.channel] = round(amps.get(name, 0.0) * 1000)
            frame = mu.sample(tuple(values))
            if frame is not None:
                frames.append(frame)
        return frames

    def _others_then_r12(self, amps: dict[str, float]) -> bytes:
        """Send this sample of every merging unit but R12's, and return R12's: both kinds of
        round start with the same burst, so the daemons woken by it compete with the
        measured frame for the CPUs alike (merging units sample together)."""
        frames = self.samples(amps)
        r12 = next(f for f in frames if self.r12.measurement.stream.dst_mac == f[:6])
        for frame in frames:
            if frame is not r12:
                self.link.send(frame)
        return r12

    def keep_streams_alive(self) -> None:
        """One sample of every merging unit at rest (R21 still picked up): real merging
        units never fall silent, and a stream that did would go stale in every daemon at
        once, a burst of status changes that belongs to no decision."""
        for frame in self.samples({}):
            self.link.send(frame)

    def _status(self, ref: bytes, entry: int, trip: bool) -> int:
        """Wait for the status GOOSE of control block `ref` with its trip entry as asked; the
        perf_counter_ns at which that frame was received (the clock stops before our own
        decode of it, as for the echo)."""
        deadline = time.monotonic() + ANSWER_TIMEOUT
        while time.monotonic() < deadline:
            frame = self.link.recv(ANSWER_TIMEOUT)
            received = time.perf_counter_ns()
            if frame is None or ref not in frame:
                continue
            if decode_frame(frame).pdu.all_data[entry].value == trip:
                return received
        raise BenchError(f"{ref.decode()} did not publish trip={trip} within "
                         f"{ANSWER_TIMEOUT:g} s")

    def _r12_status(self, trip: bool) -> int:
        return self._status(self.status_ref, R12_TRIP_ENTRY, trip)

    def decision(self) -> float:
        """One round: us from sending R12's trigger sample to its trip GOOSE."""
        trigger = self._others_then_r12({"R12": 2 * self.pickups["R12"]})
        start = time.perf_counter_ns()
        self.link.send(trigger)
        elapsed = (self._r12_status(trip=True) - start) / 1000
        r12_mu = self.mus[self.r12.measurement.stream.sv_id]
        r12_mu.skip(self.seal_in_samples)  # the reset comes after the trip's seal-in
        for frame in self.samples({"R12": 0.0}):
            self.link.send(frame)
        self._r12_status(trip=False)
        return elapsed

    def floor(self) -> float:
        """One round: us from the floor's trigger sample to its trip frame, after the same
        burst; the floor relay (in the echo peer) only decodes, compares and encodes, and its
        trip frame goes to the same ports as R12's status."""
        r12_at_rest = self._others_then_r12({})
        trigger = self.floor_mu.sample((2 * FLOOR_PICKUP_MA,))
        assert trigger is not None  # one ASDU per frame
        start = time.perf_counter_ns()
        self.link.send(trigger)
        elapsed = (self._status(self.floor_ref, 0, True) - start) / 1000
        self.link.send(r12_at_rest)
        reset = self.floor_mu.sample((0,))
        assert reset is not None
        self.link.send(reset)
        self._status(self.floor_ref, 0, False)
        return elapsed

    def echo(self) -> float:
        """One round: us from sending the echo frame to its return, after the same burst;
        R12's sample at rest follows, so its stream stays alive."""
        r12_at_rest = self._others_then_r12({})
        start = time.perf_counter_ns()
        self.link.send(self.echo_frame)
        deadline = time.monotonic() + ANSWER_TIMEOUT
        while time.monotonic() < deadline:
            frame = self.link.recv(ANSWER_TIMEOUT)
            if frame is not None and frame[14:16] == self.echo_frame[14:16]:
                elapsed = (time.perf_counter_ns() - start) / 1000
                self.link.send(r12_at_rest)
                return elapsed
        raise BenchError("the echo peer did not answer")


@dataclass
class Rounds:
    """Round times in us: R12's decisions, the bare echo, the floor relay."""

    decisions: list[float] = field(default_factory=list)
    echoes: list[float] = field(default_factory=list)
    floors: list[float] = field(default_factory=list)


def seal_in() -> float:
    """How long R12 holds a trip (its machine's seal-in), from the shipped configuration."""
    config = yaml.safe_load(GRID_DESCRIPTION.find().read_text())
    return ProtectionSettings.from_mapping(config["protection"]).trip_seal_in


def start_relay(host: Host, name: str, scd: Path, settings: Path, logs: Path
                ) -> subprocess.Popen[bytes]:
    """`ied relay` as IED `name` of `scd` on `host`'s eth0, its log in `logs`/<name>.jsonl
    and its status socket `logs`/<name>.sock; RELAY_RUNNING in the log says it is up."""
    with (logs / f"{name}.jsonl").open("wb") as log:  # a file: logs never block
        return host.popen(
            [sys.executable, "-m", "ied", "relay", "--scl", str(scd), "--ied", name,
             "--iface", "eth0", "--settings", str(settings),
             "--status-socket", str(logs / f"{name}.sock")],
            cwd=CHECKOUT, stdout=subprocess.DEVNULL, stderr=log)


def measure(rounds: int, gap: float, progress: Callable[[str], None]) -> Rounds:
    scd, settings = MICROGRID_SCD.find(), RELAY_SETTINGS.find()
    doc = load(scd)
    wirings = {name: relay_wiring(resolve_ied(doc, name)) for name in NEIGHBOURHOOD}
    groups = yaml.load(settings.read_text(), Loader=getattr(yaml, "CSafeLoader",
                                                            yaml.SafeLoader))["relays"]
    pickups = {n: max(g.pickup_a for g in SettingGroups.from_dict(groups[n]).groups)
               for n in NEIGHBOURHOOD}
    with Lab("benchrly") as lab:
        measurer = _Measurer(lab, wirings, pickups, seal_in())
        echo_host = lab.add_host("echo")
        lab.add_mdb(echo_host, ECHO_DST)
        lab.add_mdb(echo_host, FLOOR_SV.dst_mac)
        echo = echo_host.popen([sys.executable, "-m", "ied.bench.echo", "--iface", "eth0"],
                               cwd=CHECKOUT, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
        LineReader(echo.stdout, "echo peer").expect(has_event("ready"), START_TIMEOUT)
        logs = Path(tempfile.mkdtemp(prefix="ied-bench-relay-"))
        r12_socket = logs / "R12.sock"  # status sockets and progress marks of this run only
        procs = {}
        for name in NEIGHBOURHOOD:
            host = lab.add_host(name)
            for group in wirings[name].multicast_groups():
                lab.add_mdb(host, group)
            if wirings["R12"].status.dst_mac in wirings[name].multicast_groups():
                lab.add_mdb(host, FLOOR_STATUS.dst_mac)  # the floor's trip fans out alike
            procs[name] = start_relay(host, name, scd, settings, logs)
        for name in NEIGHBOURHOOD:
            wait_for_event(logs / f"{name}.jsonl", RELAY_RUNNING, procs[name], START_TIMEOUT)
        progress(f"relay: {len(NEIGHBOURHOOD)} daemons running (logs in {logs})")
        deadline = time.monotonic() + START_TIMEOUT
        while "R21" not in query(r12_socket)["neighbours_picked_up"]:  # type: ignore[operator]
            if time.monotonic() > deadline:
                raise BenchError("R12 never saw R21 picked up")
            measurer.keep_streams_alive()  # R21 picks up on these and stays picked up
            time.sleep(0.001)  # samples at about 1 kHz while R21's GOOSE travels
        for _ in range(10):  # warm-up rounds
            measurer.decision()
            measurer.echo()
            measurer.floor()
        settle_heap()
        done = Rounds()
        kinds = ((measurer.decision, done.decisions), (measurer.echo, done.echoes),
                 (measurer.floor, done.floors))
        while len(done.decisions) < rounds:
            for run_round, times in kinds:
                for _ in range(50):
                    times.append(run_round())
                    time.sleep(gap)
            if len(done.decisions) % max(50, rounds // 5) < 50:
                progress(f"relay: {len(done.decisions)}/{rounds} rounds")
        return done


def figures(done: Rounds, gap: float) -> list[Figure]:
    """R12's decision at p50, p99 and p99.9 against the echo, with the targets; then the floor
    relay at p50 and p99.9 against the same echo: what is left for R12's own stack."""
    decisions, echoes, floors = done.decisions, done.echoes, done.floors
    detail = (f"{len(decisions)} decisions, {len(echoes)} echoes and {len(floors)} floor "
              f"rounds in alternating batches, {gap * 1000:g} ms idle between rounds, each "
              "after the same burst of merging-unit samples that wakes seven daemons; "
              "decision = measurer sends R12's trigger sample -> R12 (SV in, Fig. 7 rule 1 "
              "with R21 picked up, status GOOSE out) -> measurer receives the trip frame; "
              f"means: decision {statistics.fmean(decisions):.1f} us, echo "
              f"{statistics.fmean(echoes):.1f} us, floor {statistics.fmean(floors):.1f} us")
    floor_detail = ("floor relay: a process that only decodes the sample with our codec, "
                    "compares it with a pickup and encodes a one-boolean trip GOOSE, sent to "
                    "the same ports as R12's status; the least a relay driven from Python "
                    "can do between sample and trip")
    out = []
    for name, q in zip(NAMES, (50, 99, 99.9), strict=True):
        ours, ref = percentile(decisions, q), percentile(echoes, q)
        if q == 50:
            target, met = f"<= {P50_TARGET:g}x the echo", ours / ref <= P50_TARGET
        elif q == 99.9:
            target, met = f"< {P999_LIMIT_US:g} us", ours < P999_LIMIT_US
        else:
            target, met = "", None
        out.append(Figure(name=name, value=ours, unit="us",
                          reference=f"bare AF_PACKET echo round trip p{q:g}",
                          reference_value=ref, ratio=ours / ref, target=target, met=met,
                          detail=detail))
    for name, q in zip(FLOOR_NAMES, (50, 99.9), strict=True):
        floor, ref = percentile(floors, q), percentile(echoes, q)
        out.append(Figure(name=name, value=floor, unit="us",
                          reference=f"bare AF_PACKET echo round trip p{q:g}",
                          reference_value=ref, ratio=floor / ref, detail=floor_detail))
    return out


def why_not_here() -> str:
    """Why relay daemons in a lab cannot run on this host; empty when they can."""
    if why := why_no_lab():
        return why
    if not (settings := RELAY_SETTINGS.find()).exists():
        return f"{settings} is missing (run `ied settings derive`)"
    return ""


def run(quick: bool, progress: Callable[[str], None] = lambda _: None) -> list[Figure]:
    rounds, gap = (200, 0.001) if quick else (2000, 0.002)
    if why := why_not_here():
        return [Figure(name, None, "us", "bare AF_PACKET echo round trip",
                       detail=f"not measured: {why}") for name in NAMES + FLOOR_NAMES]
    return figures(measure(rounds, gap, progress), gap)


