"""`ied bench fleet`: the whole emulator against real time, in one go.

Two runs on lab bridges with the SCL's static multicast entries, each beside its floor:
- the full fleet (40 relays and the grid), steady state then a pole-pole fault on L12, at
  1000 samples/s per merging unit;
- the L12 neighbourhood (R12, R21, R23, R24, R25, R32, R42, R52 and the grid) at 4800/s;
- a run's floor: one minimal receiver per relay of the run (recv + C decode only,
  ied.bench.floor_receiver) on the same bridge, with the same SV streams at the same rate
  from an unpaced `ied grid`.
Each gives its real-time factor (model time / wall time); the highest real-time factor the
CPUs allow at its floor (CPUs / the cores the receivers and the grid feeding them take per
second of model time), and at the relays' own measured cost with the same grid; the CPU a
relay spends per frame it receives (from /proc over the frames its counters show) beside
its floor's; the supervision events while the grid ran steady; and how idle the machine was.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from statistics import median

from ied.bench.figures import Figure
from ied.bench.model import steps_per_second
from ied.config_paths import CHECKOUT, GRID_DESCRIPTION, MICROGRID_SCD, RELAY_SETTINGS
from ied.fleet.lab import Lab, LabError
from ied.fleet.run import START_TIMEOUT, FleetRun, read_log, run_scenario, wait_for_event
from ied.fleet.usage import (
    busy_cpu_seconds,
    machine_cpu_seconds,
    session_cpu_seconds,
    session_cpu_split,
)
from ied.grid.topology import load_grid
from ied.relay.wiring import relay_wiring
from ied.runtime.child_output import LineReader, ProcessLineError, has_event
from ied.runtime.log_events import FAULT_INCEPTION, GRID_RUNNING, GRID_STOPPED, SUPERVISION
from ied.scl.loader import load
from ied.scl.model import relay_names
from ied.scl.resolve import resolve_ied
from ied.simulator.wiring import grid_wiring
from ied.supervision import Kind

NEIGHBOURHOOD = ("R12", "R21", "R23", "R24", "R25", "R32", "R42", "R52")
RTF_TARGET = 0.95
CPU_RATIO_TARGET = 1.5
FAULT = "fault: {type: pole_pole, line: L12, position_pct: 50, resistance_ohm: 0.01, " \
        "inception_ms: %d}\n"


def _scenario(folder: Path, name: str, steady_s: float, fault: bool) -> Path:
    path = folder / f"{name}.yaml"
    inception = round(steady_s * 1000)
    text = f"name: {name}\nduration_ms: {inception + (150 if fault else 0)}\n"
    path.write_text(text + (FAULT % inception if fault else ""))
    return path


def _grid_stopped(run: FleetRun) -> dict[str, object]:
    return next(r for r in read_log(run.logs["GRID"]) if r.get("event") == GRID_STOPPED)


def _steady_supervision(run: FleetRun) -> int:
    """Supervision events the relays logged between the grid's start and fault inception
    (or its stop): what a steady fleet should not have."""
    grid = read_log(run.logs["GRID"])
    start = next(r["timestamp"] for r in grid if r.get("event") == GRID_RUNNING)
    end = next((r["timestamp"] for r in grid if r.get("event") == FAULT_INCEPTION),
               next(r["timestamp"] for r in grid if r.get("event") == GRID_STOPPED))
    return sum(1 for name, path in run.logs.items() if name != "GRID"
               for r in read_log(path)
               if r.get("event") == SUPERVISION and r.get("kind") in (Kind.STALE, Kind.RECOVERED)
               and start <= r["timestamp"] <= end)


def _per_frame_us(cpu: dict[str, float], frames: dict[str, int]) -> float:
    return median(cpu[n] / frames[n] * 1e6 for n in frames if frames[n] > 0)


def _fleet(label: str, relays: list[str], rate: float, steady_s: float, folder: Path,
           progress: Callable[[str], None]) -> tuple[list[Figure], float, float]:
    """The run's figures, its relays' median CPU per frame, and the CPU seconds all its
    relays took per second of model time."""
    scenario = _scenario(folder, label.replace(" ", "-"), steady_s, fault=True)
    progress(f"fleet: {label}: {len(relays)} relays at {rate:g}/s, {steady_s:g} s steady "
             "then an L12 fault")
    run = run_scenario(scl=MICROGRID_SCD.find(), settings=RELAY_SETTINGS.find(),
                       config=GRID_DESCRIPTION.find(), scenario=scenario,
                       relays=relays, rate=rate, out=folder / label.replace(" ", "-"),
                       progress=lambda text: progress(f"fleet: {label}: {text}"))
    stopped = _grid_stopped(run)
    rtf = float(stopped["real_time_factor"])  # type: ignore[arg-type]
    per_frame = _per_frame_us(run.usage.cpu_s, run.usage.frames)
    events = _steady_supervision(run)
    detail = (f"{stopped['model_time_s']} s model in {stopped['wall_time_s']} s wall; held "
              f"{stopped['seconds_held']} s for relays ({stopped['holds']} holds), "
              f"{stopped['seconds_given_up']} s given up; machine idle "
              f"{run.usage.idle_share:.0%}")
    return [
        Figure(f"fleet {label}: real-time factor", rtf, "x", target=f">= {RTF_TARGET}",
               met=rtf >= RTF_TARGET, detail=detail),
        Figure(f"fleet {label}: supervision events in steady state", events, "events",
               target="0", met=events == 0,
               detail="stale/recovered (TAL, stream loss) between the grid's start and the "
                      "fault"),
        Figure(f"fleet {label}: machine idle", run.usage.idle_share * 100, "%",
               detail=f"over the {run.usage.wall_s:.1f} s the grid ran"),
    ], per_frame, sum(run.usage.cpu_s.values()) / float(stopped["model_time_s"])  # type: ignore[arg-type]


Reading = tuple[tuple[float, float], dict[int, tuple[float, float]]]  # machine, sessions


@dataclass(frozen=True, slots=True)
class Floor:
    """What minimal receivers at a run's relay ports cost, fed by the grid publisher alone."""

    per_frame_us: float          # median over receivers of CPU per received frame
    receiver_cores: float        # CPU seconds per model second, all receivers
    grid_cores: tuple[float, float]  # the grid publisher's: (user, kernel) per model second
    cores: float                 # the whole machine's busy CPU seconds per model second
    idle: float                  # the machine's idle share meanwhile

    @property
    def feeding_cores(self) -> float:
        """What feeding the receivers costs: the grid, and the bridge's forwarding of its
        frames wherever it ran (charged to no process on a CPU that was idle)."""
        return self.cores - self.receiver_cores


def _floor(label: str, relays: list[str], rate: float, seconds: float, folder: Path,
           progress: Callable[[str], None]) -> Floor:
    """Minimal receivers at `relays`' ports, with the SV streams those relays hear from an
    unpaced `ied grid` (only those merging units, as `ied fleet` sends): CPU per received
    frame, the cores they and the grid take per second of model time, how idle the
    machine was."""
    scl = MICROGRID_SCD.find()
    doc = load(scl)
    wirings = {name: relay_wiring(resolve_ied(doc, name)) for name in relays}
    units = grid_wiring(doc, "GRID").units_heard_by(relays)
    name = f"floor-{label}"
    scenario = _scenario(folder, name, seconds, fault=False)
    me = [sys.executable, "-m"]
    progress(f"fleet: floor ({label}): {len(relays)} minimal receivers at {rate:g}/s for "
             f"{seconds:g} s")
    with Lab(name) as lab:
        grid_host = lab.add_host("GRID")
        lab.forward_on_last_cpu(grid_host)  # as the fleet's runner does
        procs = {}
        for relay, wiring in wirings.items():
            host = lab.add_host(relay)
            lab.add_mdb(host, wiring.measurement.stream.dst_mac)
            procs[relay] = host.popen([*me, "ied.bench.floor_receiver", "--iface", "eth0"],
                                      cwd=CHECKOUT, stdout=subprocess.PIPE,
                                      stderr=subprocess.DEVNULL, text=True)
        for relay, proc in procs.items():
            assert proc.stdout is not None  # read here only up to its ready line
            try:
                LineReader(proc.stdout, f"floor receiver {relay}", proc).expect(
                    has_event("ready"), START_TIMEOUT)
            except ProcessLineError as exc:
                raise LabError(str(exc)) from None
        log = folder / f"{name}-grid.jsonl"
        with log.open("wb") as err:
            cpu0 = session_cpu_seconds(p.pid for p in procs.values())
            grid = grid_host.popen(
                [*me, "ied", "grid", "--scl", str(scl), "--iface", "eth0",
                 "--config", str(GRID_DESCRIPTION.find()), "--scenario", str(scenario),
                 "--rate", str(rate), "--merging-units", ",".join(units),
                 "--run-dir", str(folder / f"{name}-run")],
                cwd=CHECKOUT, stdout=subprocess.DEVNULL, stderr=err)
            # What the machine, the grid and the receivers spent from the grid's running line
            # to its stopped line: its samples, not its start-up. One /proc pass per look.
            sessions = [grid.pid, *(p.pid for p in procs.values())]
            window: dict[str, Reading] = {}
            last: Reading | None = None
            while grid.poll() is None:
                reading = (machine_cpu_seconds(), session_cpu_split(sessions))
                if sum(reading[1][grid.pid]):  # its session still lives
                    last = reading
                if len(window) < 2:
                    seen = {r.get("event") for r in read_log(log)}
                    for event in (GRID_RUNNING, GRID_STOPPED):
                        if event in seen:
                            window.setdefault(event, reading)
                time.sleep(0.05)
            wait_for_event(log, GRID_STOPPED, grid, timeout=seconds * 20 + 60)
            cpu1 = session_cpu_seconds(p.pid for p in procs.values())
        begin, end = window.get(GRID_RUNNING), window.get(GRID_STOPPED, last)
        if begin is None or end is None or begin is end:
            raise LabError(f"the floor's grid ({log}) was not seen running and stopping")
        frames = {}
        for relay, proc in procs.items():
            proc.terminate()
            out, _ = proc.communicate(timeout=10)
            frames[relay] = json.loads(out.strip().splitlines()[-1])["frames"]
    cpu = {relay: cpu1[p.pid] - cpu0[p.pid] for relay, p in procs.items()}
    model_s = float(next(r for r in read_log(log) if r.get("event") == GRID_STOPPED)
                    ["model_time_s"])

    def spent(sid: int) -> tuple[float, float]:
        return (end[1][sid][0] - begin[1][sid][0], end[1][sid][1] - begin[1][sid][1])

    receivers = sum(sum(spent(p.pid)) for p in procs.values())
    grid_cpu = spent(grid.pid)
    (idle0, total0), (idle1, total1) = begin[0], end[0]
    return Floor(_per_frame_us(cpu, frames), receivers / model_s,
                 (grid_cpu[0] / model_s, grid_cpu[1] / model_s),
                 busy_cpu_seconds(begin[0], end[0]) / model_s,
                 (idle1 - idle0) / max(1e-9, total1 - total0))


def _model_cores() -> float:
    """Cores the grid model alone takes at real time: steps it must make per second over
    the steps per second it makes here, at its best of three (the first is cold, and the
    floor's processes may still be leaving)."""
    grid = load_grid()
    return grid.model.steps_per_second / max(steps_per_second(grid, steps=4000)
                                             for _ in range(3))


def _allowed(label: str, what: str, cores: float, detail: str) -> Figure:
    """The highest real-time factor the CPUs allow when a second of model time costs `cores`
    CPU seconds: below the target, the target is out of reach at that cost."""
    cpus = os.cpu_count() or 1
    allowed = cpus / cores
    return Figure(
        f"fleet {label}: real-time factor the CPUs allow {what}", allowed, "x",
        reference="CPUs on this machine", reference_value=cpus,
        target=f">= {RTF_TARGET} (else {RTF_TARGET}x real time is out of reach at this cost)",
        met=allowed >= RTF_TARGET, detail=f"{cores:.2f} CPU seconds per model second: {detail}")


def run(quick: bool, progress: Callable[[str], None]) -> list[Figure]:
    relays = relay_names(load(MICROGRID_SCD.find()))
    steady = 2.0 if quick else 10.0
    runs = (("full", relays, 1000.0, steady), ("neighbourhood", list(NEIGHBOURHOOD), 4800.0,
                                               steady / 2))
    with tempfile.TemporaryDirectory(prefix="ied-bench-fleet-") as tmp:
        folder = Path(tmp)
        floors = {label: _floor(label, names, rate, seconds / 2, folder, progress)
                  for label, names, rate, seconds in runs}
        model_cores = _model_cores()
        fleets = {label: _fleet(label, names, rate, seconds, folder, progress)
                  for label, names, rate, seconds in runs}
    real_time, cpu = [], []
    for label, names, rate, _ in runs:
        floor = floors[label]
        grid = (f"feeding them {floor.feeding_cores:.2f}: the grid publisher "
                f"{floor.grid_cores[0]:.2f} in Python and C (the model alone "
                f"{model_cores:.2f}) and {floor.grid_cores[1]:.2f} in its system calls, the "
                "rest the bridge forwarding its frames on the last CPU, and whatever else ran")
        real_time.append(_allowed(
            label, "at the floor", floor.cores,
            f"the machine's busy CPU at {rate:g}/s: {len(names)} floor receivers (recv + C "
            f"decode, no relay logic or GOOSE) {floor.receiver_cores:.2f}, {grid}"))
        relay_cores = fleets[label][2]
        real_time.append(_allowed(
            label, "at the relays' cost", relay_cores + floor.feeding_cores,
            f"the {len(names)} relays {relay_cores:.2f}, measured in the fleet run, + {grid}, "
            "as at the floor"))
        us = fleets[label][1]
        cpu.append(Figure(
            f"fleet {label}: CPU per received frame per relay", us, "us/frame",
            reference="floor receiver", reference_value=floor.per_frame_us,
            ratio=us / floor.per_frame_us, target=f"<= {CPU_RATIO_TARGET}x the floor",
            met=us / floor.per_frame_us <= CPU_RATIO_TARGET,
            detail=f"floor: {len(names)} receivers doing recv + C decode only on the same "
                   f"bridge and SV load ({rate:g}/s), machine idle {floor.idle:.0%}; median "
                   "over relays of CPU seconds / frames counted while the grid ran"))
    full, hood = fleets["full"][0], fleets["neighbourhood"][0]
    return full[:1] + hood[:1] + real_time + cpu + full[1:] + hood[1:]
