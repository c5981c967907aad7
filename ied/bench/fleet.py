"""`ied bench fleet`: the whole emulator against real time, in one go.

Three runs on lab bridges with the SCL's static multicast entries:
- the full fleet (40 relays and the grid), steady state then a pole-pole fault on L12, at
  1000 samples/s per merging unit;
- the L12 neighbourhood (R12, R21, R23, R24, R25, R32, R42, R52 and the grid) at 4800/s;
- the floor: one minimal receiver per relay (recv + C decode only, ied.bench.floor_receiver)
  on the same bridge, with the same SV streams from an unpaced `ied grid`.
Each gives its real-time factor (model time / wall time), the CPU a relay spends per frame
it receives (from /proc over the frames its counters show) beside the floor's, the
supervision events while the grid ran steady, and how idle the machine was.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from statistics import median

from ied.bench.figures import Figure
from ied.bench.model import steps_per_second
from ied.config_paths import CHECKOUT, GRID_DESCRIPTION, MICROGRID_SCD, RELAY_SETTINGS
from ied.fleet.lab import Lab, LabError
from ied.fleet.run import START_TIMEOUT, FleetRun, read_log, run_scenario, wait_for_event
from ied.fleet.usage import machine_jiffies, session_cpu_seconds, session_cpu_split
from ied.grid.topology import load_grid
from ied.relay.wiring import relay_wiring
from ied.runtime.child_output import LineReader, ProcessLineError, has_event
from ied.runtime.log_events import FAULT_INCEPTION, GRID_RUNNING, GRID_STOPPED, SUPERVISION
from ied.scl.loader import load
from ied.scl.model import relay_names
from ied.scl.resolve import resolve_ied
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
           progress: Callable[[str], None]) -> tuple[list[Figure], float]:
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
    ], per_frame


def _floor(relays: list[str], rate: float, seconds: float, folder: Path,
           progress: Callable[[str], None]) -> tuple[float, float, tuple[float, float], float]:
    """CPU per received frame of minimal receivers at the full fleet's ports; the cores
    they, and the grid publisher feeding them, take per second of model time (what real
    time needs of them); and how idle the machine was."""
    scl = MICROGRID_SCD.find()
    doc = load(scl)
    wirings = {name: relay_wiring(resolve_ied(doc, name)) for name in relays}
    scenario = _scenario(folder, "floor", seconds, fault=False)
    me = [sys.executable, "-m"]
    progress(f"fleet: floor: {len(relays)} minimal receivers at {rate:g}/s for {seconds:g} s")
    with Lab("floor") as lab:
        grid_host = lab.add_host("GRID")
        procs = {}
        for name, wiring in wirings.items():
            host = lab.add_host(name)
            lab.add_mdb(host, wiring.measurement.stream.dst_mac)
            procs[name] = host.popen([*me, "ied.bench.floor_receiver", "--iface", "eth0"],
                                     cwd=CHECKOUT, stdout=subprocess.PIPE,
                                     stderr=subprocess.DEVNULL, text=True)
        for name, proc in procs.items():
            assert proc.stdout is not None  # read here only up to its ready line
            try:
                LineReader(proc.stdout, f"floor receiver {name}", proc).expect(
                    has_event("ready"), START_TIMEOUT)
            except ProcessLineError as exc:
                raise LabError(str(exc)) from None
        log = folder / "floor-grid.jsonl"
        with log.open("wb") as err:
            idle0 = machine_jiffies()
            cpu0 = session_cpu_seconds(p.pid for p in procs.values())
            grid = grid_host.popen(
                [*me, "ied", "grid", "--scl", str(scl), "--iface", "eth0",
                 "--config", str(GRID_DESCRIPTION.find()), "--scenario", str(scenario),
                 "--rate", str(rate), "--run-dir", str(folder / "floor-run")],
                cwd=CHECKOUT, stdout=subprocess.DEVNULL, stderr=err)
            grid_cpu = (0.0, 0.0)
            while grid.poll() is None:  # its CPU while it lives (a session ends with it)
                grid_cpu = max(grid_cpu, session_cpu_split([grid.pid])[grid.pid], key=sum)
                time.sleep(0.05)
            wait_for_event(log, GRID_STOPPED, grid, timeout=seconds * 20 + 60)
            cpu1 = session_cpu_seconds(p.pid for p in procs.values())
            idle1 = machine_jiffies()
        frames = {}
        for name, proc in procs.items():
            proc.terminate()
            out, _ = proc.communicate(timeout=10)
            frames[name] = json.loads(out.strip().splitlines()[-1])["frames"]
    cpu = {name: cpu1[p.pid] - cpu0[p.pid] for name, p in procs.items()}
    idle = (idle1[0] - idle0[0]) / max(1, idle1[1] - idle0[1])
    model_s = float(next(r for r in read_log(log) if r.get("event") == GRID_STOPPED)
                    ["model_time_s"])
    return (_per_frame_us(cpu, frames), sum(cpu.values()) / model_s,
            (grid_cpu[0] / model_s, grid_cpu[1] / model_s), idle)


def _model_cores() -> float:
    """Cores the grid model alone takes at real time: steps it must make per second over
    the steps per second it makes here."""
    grid = load_grid()
    return grid.model.steps_per_second / steps_per_second(grid, steps=4000)


def _real_time_floor(label: str, needed: float, detail: str) -> Figure:
    cpus = os.cpu_count() or 1
    return Figure(
        f"fleet {label}: cores real time needs at the floor", needed, "cores",
        reference="CPUs on this machine", reference_value=cpus, ratio=needed / cpus,
        target=f"< {cpus} (else {RTF_TARGET}x real time is out of reach here)",
        met=needed < cpus,
        detail=f"{detail}; before any relay logic or GOOSE")


def run(quick: bool, progress: Callable[[str], None]) -> list[Figure]:
    relays = relay_names(load(MICROGRID_SCD.find()))
    steady = 2.0 if quick else 10.0
    with tempfile.TemporaryDirectory(prefix="ied-bench-fleet-") as tmp:
        folder = Path(tmp)
        floor_us, floor_cores, grid_cores, floor_idle = _floor(relays, 1000.0, steady / 2,
                                                               folder, progress)
        model_cores = _model_cores()
        full, full_us = _fleet("full", relays, 1000.0, steady, folder, progress)
        hood, hood_us = _fleet("neighbourhood", list(NEIGHBOURHOOD), 4800.0, steady / 2,
                               folder, progress)
    floor_detail = (f"floor: {len(relays)} receivers doing recv + C decode only on the same "
                    f"bridge and SV load (1000/s), machine idle {floor_idle:.0%}; median "
                    "over relays of CPU seconds / frames counted while the grid ran")
    cpu = [Figure(f"fleet {label}: CPU per received frame per relay", us, "us/frame",
                  reference="floor receiver", reference_value=floor_us, ratio=us / floor_us,
                  target=f"<= {CPU_RATIO_TARGET}x the floor",
                  met=us / floor_us <= CPU_RATIO_TARGET, detail=floor_detail)
           for label, us in (("full", full_us), ("neighbourhood", hood_us))]
    hood_cores = floor_us * 1e-6 * len(NEIGHBOURHOOD) * 4800.0
    floors = [
        _real_time_floor("full", floor_cores + sum(grid_cores),
                         f"measured, CPU per model second at 1000/s: {len(relays)} floor "
                         f"receivers {floor_cores:.2f} + the grid publisher feeding them "
                         f"{sum(grid_cores):.2f} ({grid_cores[0]:.2f} in Python and C, "
                         f"{grid_cores[1]:.2f} in the kernel, which delivers every frame to "
                         f"its bridge ports in the sender's context; the model alone "
                         f"{model_cores:.2f})"),
        _real_time_floor("neighbourhood", hood_cores + model_cores,
                         f"estimated: {len(NEIGHBOURHOOD)} receivers at 4800 frames/s at the "
                         f"floor's {floor_us:.1f} us per frame {hood_cores:.2f} + the grid "
                         f"model alone {model_cores:.2f} (its steps/s needed over those it "
                         "makes), before SV encoding and sending"),
    ]
    return full[:1] + hood[:1] + floors + cpu + full[1:] + hood[1:]
