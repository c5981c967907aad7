"""Run a fleet: the grid-state publisher and relay IEDs, each a process in its own network
namespace on one lab bridge, through one scenario; capture the bridge and keep every log.

The bridge gets static multicast entries derived from SCL, as a managed substation switch
would have: each relay's port receives only the streams its ExtRefs name, the grid's port
only the relays' status streams. Everything is removed again at the end, also on errors.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
from collections import Counter
from collections.abc import Callable, Collection, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any

from ied.fleet.impaired import ImpairmentPlan, ImpairmentStage
from ied.fleet.lab import Lab, LabError, wait_until
from ied.fleet.supervisor import Kill, Restart, Supervisor
from ied.fleet.usage import Usage, frames_counted, machine_cpu_seconds, session_cpu_seconds
from ied.relay.silence import SilentWindow
from ied.relay.status import query
from ied.relay.wiring import RelayWiring, relay_wiring
from ied.runtime.child_output import LogFollower, ProcessLineError, has_event
from ied.runtime.log_events import RELAY_RESTARTED, RELAY_RUNNING
from ied.runtime.logging import timestamp
from ied.runtime.pacing import ModelTimeReader, board_path, mark_path
from ied.scl.loader import load
from ied.scl.resolve import resolve_ied
from ied.simulator.wiring import grid_wiring

START_TIMEOUT = 60.0  # seconds for every relay to come up (41 Python processes on 2 cores)
# The simulator must keep the wall clock's pace while 40 relay processes compete for two
# cores; a fair share (1/41) is far too little, so it runs at a higher priority, as a
# real-time simulator would.
SIMULATOR_NICE = "-15"


@dataclass(frozen=True, slots=True)
class ImpairedRun:
    """What the impairment stage did in a run, and what it cost."""

    plan: ImpairmentPlan
    ports: tuple[str, ...]
    counters: dict[str, dict[str, dict[str, float]]]  # port -> direction -> counter
    cpu_s: float                                      # the stage's CPU, over the whole run


@dataclass(frozen=True, slots=True)
class FleetRun:
    capture: Path
    logs: dict[str, Path]          # IED name -> its JSON-lines log
    captured: int
    dropped: int
    usage: Usage                   # from the grid's start to its end: the scenario itself
    restarts: tuple[Restart, ...] = ()  # relays that died while the grid ran (ied.fleet.supervisor)
    # the relays' GOOSE subscriber events during the scenario, summed ("kind:reason" -> n)
    goose_events: dict[str, int] = field(default_factory=dict)
    impairment: ImpairedRun | None = None


def read_log(path: Path) -> list[dict[str, Any]]:
    records = []
    for line in path.read_text(errors="replace").splitlines():
        try:
            records.append(json.loads(line))
        except ValueError:
            records.append({"event": "non-JSON output", "text": line})
    return records


def read_logs(run: FleetRun) -> dict[str, list[dict[str, Any]]]:
    """Every IED's log of a run, read."""
    return {name: read_log(path) for name, path in run.logs.items()}


def wait_for_event(path: Path, event: str, proc: subprocess.Popen[bytes],
                   timeout: float = START_TIMEOUT) -> None:
    """Until the process's JSON-lines log at `path` holds `event`; LabError if the process
    exits first or `timeout` s pass."""
    try:
        LogFollower(path, proc).expect(has_event(event), timeout)
    except ProcessLineError as exc:
        raise LabError(str(exc)) from None


def _wait_until_heard(wirings: dict[str, RelayWiring], sockets: Callable[[str], Path],
                      timeout: float, quiet: Collection[str] = ()) -> None:
    """Until every relay has heard each running neighbour but the `quiet` ones (silent
    from the start): started one after the other, a relay misses the first bursts of those
    started before it, and hears their heartbeat."""
    running = {w.status.gocb_ref for name, w in wirings.items() if name not in quiet}
    waiting = set(wirings)

    def ready() -> bool:
        for name in sorted(waiting):
            try:
                unheard = set(query(sockets(name))["unheard_streams"])  # type: ignore[arg-type]
            except (OSError, ValueError):
                continue
            if not unheard & running:
                waiting.discard(name)
        return not waiting

    wait_until(ready, "every relay hearing its running neighbours", timeout)


@dataclass(frozen=True, slots=True)
class Reading:
    """One look at the relays' CPU and counters, and the machine's idle time."""

    wall: float
    machine: tuple[float, float]             # machine_cpu_seconds()
    pids: dict[str, int]
    cpu: dict[str, float]
    frames: dict[str, int]                   # where the relay answered
    goose_events: dict[str, Counter[str]]    # per relay, where it answered

    @classmethod
    def take(cls, procs: dict[str, subprocess.Popen[bytes]],
             sockets: Callable[[str], Path]) -> Reading:
        wall, machine = time.monotonic(), machine_cpu_seconds()
        pids = {name: p.pid for name, p in procs.items()}
        cpu = session_cpu_seconds(pids.values())
        frames, goose = {}, {}
        for name in procs:
            try:
                counters = query(sockets(name))["counters"]  # type: ignore[arg-type]
            except (OSError, ValueError):
                continue
            frames[name] = frames_counted(counters)
            goose[name] = Counter(counters["goose"])
        return cls(wall, machine, pids, {name: cpu[pid] for name, pid in pids.items()},
                   frames, goose)

    def restarted(self, start: Reading, name: str) -> bool:
        """A relay started again is a new process: its counters began at zero again, and
        its CPU before the restart is not read."""
        return start.pids.get(name) != self.pids[name]

    def since(self, start: Reading) -> Usage:
        idle = self.machine[0] - start.machine[0]
        total = max(1e-9, self.machine[1] - start.machine[1])
        return Usage(self.wall - start.wall, idle / total,
                     {n: self.cpu[n] - start.cpu[n] for n in self.cpu
                      if not self.restarted(start, n)},
                     {n: n_end if self.restarted(start, n) else n_end - start.frames[n]
                      for n, n_end in self.frames.items()
                      if n in start.frames or self.restarted(start, n)})

    def goose_events_since(self, start: Reading) -> dict[str, int]:
        """The relays' GOOSE subscriber events between the two readings, summed."""
        total: Counter[str] = Counter()
        for name, events in self.goose_events.items():
            total.update(events if self.restarted(start, name)
                         else events - start.goose_events.get(name, Counter()))
        return dict(+total)  # as Counter subtraction does: no zero entries


def _await_restarts(restarts: Sequence[Restart], procs: dict[str, subprocess.Popen[bytes]],
                    logs: dict[str, Path]) -> None:
    """A relay started again before the grid ended is given START_TIMEOUT to come up, so its
    log says whether it did, whatever the host's load; it is stopped with the others after.
    One that dies again meanwhile is not waited for."""
    for name, n in Counter(r.relay for r in restarts if r.restarted).items():
        def up(name: str = name, lives: int = n + 1) -> bool:
            return procs[name].poll() is not None or sum(
                r.get("event") == RELAY_RUNNING for r in read_log(logs[name])) >= lives
        wait_until(up, f"{name}, started again,", START_TIMEOUT, interval=0.05)


def _note_restart(log: Path, restart: Restart) -> None:
    """The runner's line in a restarted relay's log, between its two lives."""
    record = {"ied": restart.relay, "event": RELAY_RESTARTED, "level": "info",
              "timestamp": timestamp(),
              "restart": restart.attempt, "ended": restart.how, "killed": restart.killed,
              "died_at_model_time_s": restart.died_at_s,
              "model_time_s": restart.restarted_at_s}
    with log.open("a") as f:
        f.write(json.dumps(record) + "\n")


def run_fleet(*, scl: Path, relays: Sequence[str], grid_argv: Sequence[str],
              relay_argv: Callable[[str], list[str]], status_socket: Callable[[str], Path],
              out: Path, progress: Callable[[str], None], grid_name: str = "GRID",
              kills: Sequence[Kill] = (), restart_after: float = 0.0,
              impairment: ImpairmentPlan | None = None,
              quiet: Collection[str] = ()) -> FleetRun:
    """Start the relays, then the grid with `grid_argv` (it ends when its scenario does);
    `quiet` relays are silent from the start, and not waited for to be heard.
    While it runs, a relay that dies is started again and `kills` are carried out
    (ied.fleet.supervisor); the grid keeps its board beside the status sockets. With
    `impairment`, its ports (hosts) reach the bridge through the impairment stage."""
    doc = load(scl)
    wirings = {name: relay_wiring(resolve_ied(doc, name)) for name in relays}
    log_dir = out / "logs"
    log_dir.mkdir(parents=True, exist_ok=True)
    logs = {name: log_dir / f"{name}.jsonl" for name in (grid_name, *relays)}
    me = [sys.executable, "-m", "ied"]
    files: list[IO[bytes]] = []
    with Lab("fleet") as lab:
        progress(f"building the lab: a bridge and {len(relays) + 1} namespaces")
        impaired = [] if impairment is None else impairment.ports_of([grid_name, *relays])
        grid_host = lab.add_host(grid_name, impaired=grid_name in impaired)
        hosts = {name: lab.add_host(name, impaired=name in impaired) for name in relays}
        if lab.forward_on_last_cpu(grid_host) is None:
            progress("the kernel has no RPS: the grid's frames are forwarded as it sends them")
        for name, wiring in wirings.items():
            for group in wiring.multicast_groups():
                lab.add_mdb(hosts[name], group)
            lab.add_mdb(grid_host, wiring.status.dst_mac)
        capture_path = (out / "capture.pcap").resolve()
        capture = lab.capture(capture_path)
        progress(f"capturing the bridge to {capture_path}")

        def launch(name: str, mode: str = "wb") -> subprocess.Popen[bytes]:
            files.append(logs[name].open(mode))
            return hosts[name].popen([*me, *relay_argv(name)],
                                     stdout=subprocess.DEVNULL, stderr=files[-1])

        def relaunch(name: str, death: Restart) -> subprocess.Popen[bytes]:
            _note_restart(logs[name], death)
            return launch(name, "ab")  # its log goes on

        def gone(name: str) -> None:
            """As a relay that stops does itself: the grid stops waiting for it."""
            mark_path(status_socket(name)).unlink(missing_ok=True)

        stage = None
        try:
            if impairment is not None:
                every = {grid_name: grid_host, **hosts}
                stage = ImpairmentStage(lab, [every[name] for name in impaired],
                                        impairment.spec, impairment.seed,
                                        log_dir / "impairment.jsonl")
                progress(f"impairing {', '.join(impaired)}: {impairment.spec.text()}")
            procs = {name: launch(name) for name in relays}
            for n, name in enumerate(relays, 1):
                wait_for_event(logs[name], RELAY_RUNNING, procs[name])
                if n % 10 == 0 or n == len(relays):
                    progress(f"{n}/{len(relays)} relays running")
            _wait_until_heard(wirings, status_socket, START_TIMEOUT, quiet)
            progress("every relay hears its neighbours")
            files.append(logs[grid_name].open("wb"))
            progress("starting the grid-state publisher; the scenario runs")
            start = Reading.take(procs, status_socket)
            grid = grid_host.popen(["nice", "-n", SIMULATOR_NICE, *me, *grid_argv],
                                   stdout=subprocess.DEVNULL, stderr=files[-1])
            model_time = ModelTimeReader(board_path(status_socket(grid_name).parent))
            supervisor = Supervisor(procs, relaunch, gone, model_time, progress,
                                    kills=kills, restart_after=restart_after)
            try:
                grid_code = supervisor.watch(grid)
            finally:
                model_time.close()
            if grid_code != 0:
                tail = logs[grid_name].read_text(errors="replace").strip().splitlines()[-3:]
                raise LabError(f"the grid publisher failed: {' | '.join(tail)}")
            end = Reading.take(procs, status_socket)
            _await_restarts(supervisor.restarts, procs, logs)
            usage = end.since(start)
            progress("scenario over; stopping the relays")
            for proc in procs.values():
                proc.terminate()
            for proc in procs.values():
                proc.wait(timeout=10)
        finally:
            stage_cpu_s = 0.0 if stage is None else stage.stop()
            for f in files:
                f.close()
        stats = capture.stop()
    impaired_run = None
    if stage is not None:
        impaired_run = ImpairedRun(impairment, tuple(impaired), stage.counters(), stage_cpu_s)
    return FleetRun(capture_path, logs, stats.captured, stats.dropped, usage,
                    tuple(supervisor.restarts), end.goose_events_since(start),
                    impaired_run)


def run_scenario(*, scl: Path, settings: Path, config: Path, scenario: Path | Sequence[Path],
                 relays: Sequence[str], rate: float | None, out: Path,
                 progress: Callable[[str], None], kills: Sequence[Kill] = (),
                 restart_after: float = 0.0,
                 impairment: ImpairmentPlan | None = None,
                 keys: Path | None = None,
                 silent: Mapping[str, Sequence[SilentWindow]] | None = None) -> FleetRun:
    """`run_fleet` for `ied fleet`'s command lines: every process from the same SCL,
    settings, configuration and key file (if any), status sockets and progress marks under
    out/run, and only the merging units some running relay listens to. Several scenarios
    run back to back on one fleet (ied.grid.programme); a relay with `silent` windows is
    failed silent in them (ied.relay.silence)."""
    silent = silent or {}
    wiring = grid_wiring(load(scl), "GRID")
    common = ["--scl", str(scl.resolve()), "--iface", "eth0",
              *(["--keys", str(keys.resolve())] if keys is not None else [])]
    run_dir = (out / "run").resolve()

    def socket(name: str) -> Path:
        return run_dir / f"{name}.sock"

    return run_fleet(
        scl=scl, relays=relays, out=out, progress=progress, kills=kills,
        restart_after=restart_after, impairment=impairment,
        quiet=[name for name, windows in silent.items()
               if any(w.covers(0.0) for w in windows)],
        grid_argv=["grid", *common,
                   *(arg for path in ([scenario] if isinstance(scenario, Path) else scenario)
                     for arg in ("--scenario", str(path.resolve()))),
                   "--config", str(config.resolve()),
                   *(["--rate", str(rate)] if rate is not None else []),
                   "--merging-units", ",".join(wiring.units_heard_by(relays)),
                   *(["--status-wait", f"{impairment.status_wait_ms():g}"]
                     if impairment is not None else []),
                   "--run-dir", str(run_dir)],
        relay_argv=lambda name: ["relay", *common, "--ied", name,
                                 "--settings", str(settings.resolve()),
                                 "--config", str(config.resolve()),
                                 "--status-socket", str(socket(name)),
                                 *(arg for w in silent.get(name, ())
                                   for arg in ("--silent", w.text()))],
        status_socket=socket)
