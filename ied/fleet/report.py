"""The report of a fleet run: what each relay decided and when, what the grid did, whether
the fault was cleared, and what crossed the wire; plus a picture of the currents.

Times are model time from the grid's "fault inception": the grid logs model time, the
relays decide on their merging unit's sample clock, and the picture counts samples. Sample n
is measured at model time n / rate and carries smpCnt n, so the three agree.
"""

from __future__ import annotations

import shutil
import subprocess
from collections import Counter
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ied.fleet.decisions import Log, fault_inception, outcome
from ied.fleet.figure import Panel, draw, idmt_trip_ms
from ied.fleet.impaired_report import comparison_lines, operations, same_decisions, stage_lines
from ied.fleet.run import FleetRun, read_logs
from ied.fleet.supervisor import Restart
from ied.fleet.wire_clock import SampleClock
from ied.grid.scenario import Scenario
from ied.link.pcap import PcapReader
from ied.protection.groups import SettingGroups
from ied.render import decode_packet
from ied.runtime.log_events import (
    BREAKER_OPEN,
    GRID_RUNNING,
    GRID_STOPPED,
    RELAY_RUNNING,
    RELAY_STOPPED,
    RELAYS_PACED_AGAIN,
    TRIP_RECEIVED,
)
from ied.simulator.wiring import GridWiring


@dataclass(frozen=True, slots=True)
class WireView:
    frames: Counter[str]
    malformed: int
    currents: dict[str, list[tuple[float, float]]]   # relay -> (model time, amps)
    first_trip_frame: dict[str, float]                # relay -> model time it was seen at
    first_pickup_frame: dict[str, float]              # relay -> model time, pickup set


def wire_view(capture: Path, wiring: GridWiring, watch: Sequence[str]) -> WireView:
    """Decode the capture: frame counts, the watched relays' currents and trip frames, on
    the model's time axis (each merging unit's sample counter at its announced rate), so a
    simulation that ran behind the wall clock still plots as the grid lived it."""
    channel = {(mu.stream.sv_id, i): relay for mu in wiring.merging_units
               for i, relay in enumerate(mu.relays) if relay in watch}
    frames: Counter[str] = Counter()
    malformed = 0
    currents: dict[str, list[tuple[float, float]]] = {r: [] for r in watch}
    trips: dict[str, float] = {}
    pickups: dict[str, float] = {}
    clock = SampleClock()
    with PcapReader(capture) as reader:
        for packet in reader:
            record = decode_packet(packet.index, *packet.l2())
            if record is None:
                frames["other"] += 1
                continue
            if "error" in record:
                malformed += 1
                continue
            frames[record["protocol"]] += 1
            if record["protocol"] == "sv":
                for asdu in record["asdus"]:
                    at = clock.sample(asdu)
                    for i, sample in enumerate(asdu["samples"]):
                        relay = channel.get((asdu["svID"], i))
                        if relay is not None:
                            currents[relay].append((at, sample["value"] / 1000))
            elif record["gocbRef"].endswith("$GO$gcbStatus"):
                relay = record["gocbRef"].split("PROT/")[0]
                if record["allData"][0]["value"]:
                    pickups.setdefault(relay, clock.now)
                if record["allData"][2]["value"]:
                    trips.setdefault(relay, clock.now)
    return WireView(frames, malformed, currents, trips, pickups)


def tshark_summary(capture: Path) -> str:
    if shutil.which("tshark") is None:
        return "tshark is not installed: no second opinion on the capture"
    done = subprocess.run(["tshark", "-r", str(capture), "-q", "-z", "expert"],
                          capture_output=True, text=True, check=False)
    return done.stdout.strip() or "tshark: no expert information (no warnings, no errors)"


CLEARED_A = 1.0  # a watched relay's last captured sample below this: the fault current ended


@dataclass(frozen=True, slots=True)
class WrittenReport:
    """What the report found, for callers that judge the run (`ied paper`)."""

    path: Path
    trips: dict[str, int]          # relay -> rule of its first trip
    opened: frozenset[str]         # breakers the grid opened
    cleared: bool                  # every fault-line relay's current ended
    trip_frames_ms: dict[str, float]  # relay -> its first trip GOOSE on the wire, from inception
    idmt_ms: dict[str, float | None]  # watched relay -> standard-inverse trip, same waveform
    peak_a: dict[str, float]          # watched relay -> its highest current after inception
    pickup_a: dict[str, float | None]  # watched relay -> the pickup its picture shows


def expectation_lines(scenario: Scenario, trips: Mapping[str, int],
                      opened: frozenset[str]) -> list[str]:
    """The scenario's `expect` against what happened: empty when it expects nothing."""
    checks = []
    if scenario.expected_trips is not None:
        want = dict(scenario.expected_trips)
        checks.append(("trips (relay: rule)", _pairs(want), _pairs(trips), want == dict(trips)))
    if scenario.expected_breakers is not None:
        want_open = scenario.expected_breakers
        checks.append(("breakers open", ", ".join(sorted(want_open)) or "none",
                       ", ".join(sorted(opened)) or "none", want_open == opened))
    if not checks:
        return []
    met = all(ok for *_, ok in checks)
    lines = ["## Against the scenario's expectation", "",
             f"**{'As expected.' if met else 'NOT as expected.'}**", "",
             "| | expected | happened | |", "|---|---|---|---|"]
    lines += [f"| {what} | {want} | {got} | {'yes' if ok else 'NO'} |"
              for what, want, got, ok in checks]
    return [*lines, ""]


def restart_lines(restarts: Sequence[Restart], t0: float | None,
                  paced_again: Sequence[tuple[str, float]] = ()) -> list[str]:
    """The relays that died while the grid ran, what the fleet's supervisor did, and when
    the grid paced each one started again (`paced_again`: relay and model time, from its
    log); empty when none died."""
    if not restarts:
        return []

    def at(t: float | None) -> str:
        if t is None:
            return "-"
        return f"{t * 1000:.1f} ms" + ("" if t0 is None else f" ({(t - t0) * 1000:+.1f})")

    lines = ["## Relays that died (fleet supervisor)", "",
             "Model time, and in brackets from fault inception.", "",
             "| relay | ended | found gone | started again | paced again | restart |",
             "|---|---|---|---|---|---|"]
    for i, r in enumerate(restarts):
        how = f"{r.how}{' (--kill)' if r.killed else ''}"
        again = at(r.restarted_at_s) if r.restarted else "no: it stays down"
        # paced in this life: after its start, before the same relay's next death
        died_next = next((n.died_at_s for n in restarts[i + 1:]
                          if n.relay == r.relay and n.died_at_s is not None), float("inf"))
        paced = next((at(t) for relay, t in paced_again if relay == r.relay
                      and r.restarted_at_s is not None and r.restarted_at_s <= t < died_next),
                     "-")
        lines.append(f"| {r.relay} | {how} | {at(r.died_at_s)} | {again} | {paced} "
                     f"| {r.attempt} |")
    counted = Counter(r.relay for r in restarts if r.restarted)
    lines += ["", "Restarts: " + (", ".join(f"{relay} {n}x" for relay, n in
                                            sorted(counted.items())) or "none"), ""]
    return lines


def _pairs(trips: Mapping[str, int]) -> str:
    return ", ".join(f"{r}: {rule}" for r, rule in sorted(trips.items())) or "none"


def _group_at(changes: Sequence[tuple[float, int]], at_ms: float, started_in: int) -> int:
    """The relay's group at `at_ms`, from its (ms, group) changes in time order."""
    return next((g for t, g in reversed(changes) if t <= at_ms), started_in)


def figure_panels(logs: Mapping[str, Log], grid_name: str, view: WireView,
                  relays: Sequence[str], groups: Mapping[str, SettingGroups],
                  t0: float | None) -> list[Panel]:
    """Per watched relay: its captured current, active pickup and the instants that matter,
    in ms from inception, with the IDMT relay's trip and breaker instants beside them."""
    start = t0 or 0.0
    grid_log = logs[grid_name]
    panels = []
    for relay in relays:
        if relay not in logs or relay not in groups:
            continue
        log = logs[relay]
        running = next((r for r in log if r.get("event") == RELAY_RUNNING), {})
        pickup = next((r for r in log if r.get("decision") == "Pickup"), None)
        changes = [((r["time"] - start) * 1000, int(r["group"])) for r in log
                   if r.get("decision") == "GroupChange"]  # (ms from inception, group)
        started_in = int(running.get("group", 1))
        strval = groups[relay].group
        group = strval(int(pickup["group"]) if pickup else _group_at(changes, 0.0, started_in))
        ms = [((t - start) * 1000, a) for t, a in view.currents.get(relay, [])]
        # the active pickup over the captured current: the group at its first sample, then
        # every change up to its last
        first_ms, last_ms = (ms[0][0], ms[-1][0]) if ms else (0.0, 0.0)
        active_pickups = [(first_ms, strval(_group_at(changes, first_ms, started_in)).pickup_a)]
        active_pickups += [(t, strval(g).pickup_a) for t, g in changes if first_ms < t <= last_ms]
        events = []
        if pickup is not None:
            events.append((f"{relay} pickup", (pickup["time"] - start) * 1000))
        for name in running.get("neighbours", []):
            if name in view.first_pickup_frame and view.first_pickup_frame[name] >= start:
                events.append((f"neighbour {name} pickup GOOSE",
                               (view.first_pickup_frame[name] - start) * 1000))
        if relay in view.first_trip_frame:
            events.append((f"{relay} trip GOOSE", (view.first_trip_frame[relay] - start) * 1000))
        opened = next((r for r in grid_log if r.get("event") == BREAKER_OPEN
                       and r.get("relay") == relay), None)
        received = next((r for r in grid_log if r.get("event") == TRIP_RECEIVED), None)
        open_ms = None if opened is None else (opened["model_time_s"] - start) * 1000
        if open_ms is not None:
            events.append((f"{relay} breaker open", open_ms))
        idmt = idmt_trip_ms(ms, group.pickup_a, group.time_multiplier, group.curve, open_ms)
        clearing_ms = (None if received is None else
                       (received["opens_at_s"] - received["model_time_s"]) * 1000)
        panels.append(Panel(relay, ms, group.pickup_a, events, idmt,
                            None if idmt is None or clearing_ms is None else idmt + clearing_ms,
                            active_pickups))
    return panels


def late_line(logs: Mapping[str, Log]) -> str:
    """Whether every relay took its neighbours' statuses at their samples (docs/pacing.md,
    rule 7), from the relays' stopped lines."""
    late: dict[str, int] = {}
    for name, log in sorted(logs.items()):
        for record in log:  # a relay the fleet restarted stopped more than once: the sum
            if record.get("event") == RELAY_STOPPED and record.get("neighbour_statuses_late"):
                late[name] = late.get(name, 0) + record["neighbour_statuses_late"]
    if not late:
        return "- Neighbour statuses: every one taken at its sample (docs/pacing.md)"
    return ("- Neighbour statuses taken late, at the next sample: "
            + ", ".join(f"{name} {n}" for name, n in late.items()) + " (docs/pacing.md)")


def write_report(run: FleetRun, wiring: GridWiring, scenario: Scenario, out: Path,
                 fault_line_relays: Sequence[str], groups: Mapping[str, SettingGroups],
                 also_watch: Sequence[str] = (), baseline: FleetRun | None = None
                 ) -> WrittenReport:
    """`fault_line_relays` decide whether the fault was cleared; they and `also_watch` (a
    backup relay such as R12) get a panel in the picture and an IDMT comparison. An impaired
    run's report says what the impairment did; `baseline`, the same scenario unimpaired,
    adds whether the decisions are the same and the operate-time cost."""
    logs = read_logs(run)
    grid_log = logs[wiring.name]
    inception = fault_inception(grid_log)
    t0 = inception["model_time_s"] if inception else None

    def rel(record: dict[str, Any]) -> str:
        """Model time from fault inception: relays time decisions on their merging unit's
        sample clock (from the grid's first sample), the grid logs model time."""
        t = record.get("model_time_s", record.get("time"))
        return f"{(t - t0) * 1000:.2f} ms" if t0 is not None and t is not None else "-"

    trips, breakers = outcome(logs, wiring.name)
    lines = [f"# Fleet run: {scenario.name}", ""]
    started = next((r for r in grid_log if r.get("event") == GRID_RUNNING), {})
    stopped = next((r for r in grid_log if r.get("event") == GRID_STOPPED), {})
    lines += [
        f"- IEDs: {len(run.logs) - 1} relays and the grid-state publisher, one process and "
        "one network namespace each",
        f"- Sampled Values: {started.get('rate')} samples/s per merging unit, "
        f"{started.get('merging_units')} merging units",
        f"- Fault: {inception['fault'] if inception else 'none'}"
        + (f" at model time {inception['model_time_s'] * 1000:.2f} ms" if inception else ""),
        f"- Model time {stopped.get('model_time_s')} s in {stopped.get('wall_time_s')} s "
        f"wall time (real-time factor {stopped.get('real_time_factor')}; "
        + (f"cell {stopped['cell'] + 1} of a programme run back to back, whose grid log "
           "has the pacing figures)" if "cell" in stopped else
           f"{stopped.get('seconds_given_up')} s given up to keep pace; "
           f"{stopped.get('seconds_held')} s held in {stopped.get('holds')} waits for relays "
           f"{started.get('lead_samples')} sample(s) behind, docs/pacing.md)"),
        f"- Breakers open at the end: {', '.join(stopped.get('breakers_open', [])) or 'none'}",
        late_line(logs),
        "",
        *expectation_lines(scenario, trips, breakers),
        *restart_lines(run.restarts, t0,
                       [(relay, r["model_time_s"]) for r in grid_log
                        if r.get("event") == RELAYS_PACED_AGAIN for relay in r["relays"]]),
        "## Protection decisions", "",
        "Model time from fault inception: each relay's decision on its merging unit's sample "
        "clock, from its own log.", "",
        "| relay | picked up | rule 2 armed | tripped | rule | neighbours that decided |",
        "|---|---|---|---|---|---|",
    ]
    for name, log in sorted(logs.items()):
        if name == wiring.name:
            continue
        records = [r for r in log if "decision" in r]
        pickup = next((r for r in records if r["decision"] == "Pickup"), None)
        armed = next((r for r in records if r["decision"] == "TripDelayed"), None)
        trip = next((r for r in records if r["decision"] == "Trip"), None)
        if pickup is None and trip is None:
            continue
        lines.append(
            f"| {name} | {rel(pickup) if pickup else '-'} | {rel(armed) if armed else '-'} | "
            f"{rel(trip) if trip else '-'} | {trip['rule'] if trip else '-'} | "
            f"{', '.join(trip['neighbours']) if trip else '-'} |")
    lines += ["", "## Breaker operations (grid-state publisher)", "",
              "| relay | trip GOOSE received | breaker open |", "|---|---|---|"]
    received = {r["relay"]: r for r in grid_log if r.get("event") == TRIP_RECEIVED}
    opened = {r["relay"]: r for r in grid_log if r.get("event") == BREAKER_OPEN}
    for relay in sorted(received):
        done = opened.get(relay)
        lines.append(f"| {relay} | {rel(received[relay])} | {rel(done)} |" if done else
                     f"| {relay} | {rel(received[relay])} | not yet |")
    watch = [*fault_line_relays, *(r for r in also_watch if r not in fault_line_relays)]
    view = wire_view(run.capture, wiring, watch)
    lines += ["", "## Was the fault cleared?", ""]
    for relay in fault_line_relays:
        samples = view.currents.get(relay, [])
        if samples:
            peak = max(abs(a) for _, a in samples)
            lines.append(f"- {relay}: peak {peak:.0f} A, last sample {samples[-1][1]:.1f} A")
    cleared = all(view.currents.get(r) and abs(view.currents[r][-1][1]) < CLEARED_A
                  for r in fault_line_relays)
    panels = figure_panels(logs, wiring.name, view, watch, groups, t0)
    drawn = draw(panels, scenario.name, out / "currents.png", out / "currents.svg")
    lines += ["", "![currents](currents.png)" if drawn else
              "(no picture: install the `plot` extra, `pip install -e '.[plot]'`)", ""]
    if drawn:
        lines += ["The IDMT instants are those of a standard-inverse relay with the same "
                  "pickup and TMS on the same captured current, held at its value at the "
                  "breaker opening as if nothing had cleared the fault.", ""]
    if run.impairment is not None:
        lines += stage_lines(run.impairment, run.goose_events,
                             None if baseline is None else baseline.goose_events)
    if baseline is not None:
        unimpaired = read_logs(baseline)
        base_inception = fault_inception(unimpaired[wiring.name])
        lines += comparison_lines(
            operations(logs, wiring.name, t0 or 0.0),
            operations(unimpaired, wiring.name,
                       base_inception["model_time_s"] if base_inception else 0.0),
            same_decisions(logs, unimpaired, wiring.name))
    lines += ["## On the wire", "",
              f"- Capture `{run.capture.name}`: {run.captured} frames captured, "
              f"{run.dropped} dropped by the kernel",
              f"- GOOSE frames: {view.frames['goose']}, SV frames: {view.frames['sv']}, "
              f"other: {view.frames['other']}, malformed: {view.malformed}",
              "", "```", tshark_summary(run.capture), "```", ""]
    report = out / "report.md"
    report.write_text("\n".join(lines))
    start = t0 or 0.0
    trip_frames = {relay: (t - start) * 1000 for relay, t in view.first_trip_frame.items()
                   if t >= start}
    peaks = {relay: max((abs(a) for t, a in samples if t >= start), default=0.0)
             for relay, samples in view.currents.items()}
    return WrittenReport(report, trips, breakers, cleared, trip_frames,
                         {panel.relay: panel.idmt_trip_ms for panel in panels}, peaks,
                         {panel.relay: panel.pickup_a for panel in panels})
