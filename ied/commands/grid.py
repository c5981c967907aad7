"""`ied grid`: the grid-state publisher, standing in for the paper's OPAL-RT simulator.

    ied grid --scl scl/microgrid.scd --iface eth0 [--scenario FILE ...] [--rate N] [--keys FILE]

It runs the grid model at the pace of the wall clock, sends every merging unit's currents as
Sampled Values and the grid condition as GOOSE, and opens a relay's breaker 24 ms after its
trip GOOSE arrives. It never runs more than `emulation.max_lead_ms` ahead of the
slowest relay that keeps a progress mark in `--run-dir` (ied.runtime.pacing), and holds
the fleet until that relay catches up; when the host cannot keep pace it slows the
simulation down, says so in the log, and never skips a sample. Fault inception and every
breaker operation are logged with model and wall-clock time. With `--keys`, the merging
units and the grid condition the key file lists are signed, and the relays' trips it lists
must carry a valid IEC 62351-6 tag (ied.security.streams).
"""

from __future__ import annotations

import argparse
from functools import partial
from pathlib import Path

import yaml

from ied.commands.common import add_iface_args, load_keys, open_link
from ied.config_paths import GRID_DESCRIPTION
from ied.errors import UsageError
from ied.grid.programme import Programme
from ied.grid.scenario import Scenario, ScenarioError, load_scenario
from ied.grid.topology import GridConfigError, load_grid
from ied.protection.settings import ProtectionSettings
from ied.relay.status import STATUS_DIR
from ied.runtime.daemon import Daemon
from ied.runtime.log_events import GRID_RUNNING, GRID_STOPPED, RELAYS_PACED_AGAIN
from ied.runtime.pacing import MAX_HOLD, RelayMarks, SimulatorBoard, board_path
from ied.scl.errors import SclError
from ied.scl.loader import load
from ied.simulator.node import FIRST_SAMPLE, GridNode, GridOutput
from ied.simulator.wiring import grid_wiring

MAX_LAG = 0.020       # seconds behind schedule before the simulation slows down
REPORT_EVERY = 1.0    # seconds between "behind real time" warnings
HOLD_POLL = 0.0002    # seconds between looks at the relays' marks while holding
GONE_EVERY = 0.05     # seconds between looks for relays that stopped (while holding) or
                      # that run again (while any is not paced)
STATUS_WAIT_MS = 200.0  # how long a sample waits for a relay's status on its way to the
                        # grid, unless emulation.status_wait_ms or --status-wait says


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("grid", help="run the grid-state publisher (the simulator)")
    p.add_argument("--scl", type=Path, required=True)
    p.add_argument("--ied", default="GRID", help="the grid IED's name in the SCL")
    add_iface_args(p, keys=True)
    p.add_argument("--scenario", type=Path, action="append", default=None,
                   help="scenario YAML; given more than once, the scenarios run back to back "
                        "on one clock, each from its own steady state (ied.grid.programme)")
    p.add_argument("--config", type=Path, default=GRID_DESCRIPTION)
    p.add_argument("--rate", type=float, default=None,
                   help="samples/s (default: the merging units' smpRate from SCL)")
    p.add_argument("--duration", type=float, default=None,
                   help="seconds of model time (default: the scenario's, else forever)")
    p.add_argument("--merging-units", default=None,
                   help="comma-separated merging units to send (default: all)")
    p.add_argument("--simulation", action="store_true")
    p.add_argument("--run-dir", type=Path, default=STATUS_DIR,
                   help="where the relays keep their status sockets and progress marks "
                        "(default %(default)s)")
    p.add_argument("--lead", type=int, default=None,
                   help="samples the simulator may run ahead of the slowest relay "
                        "(default: emulation.max_lead_ms of --config at the rate, at least 1)")
    p.add_argument("--status-wait", type=float, default=None, metavar="MS",
                   help="milliseconds a sample waits for a relay's status that has not "
                        "reached the grid before the fleet goes on without it (default: "
                        "emulation.status_wait_ms of --config)")
    p.set_defaults(func=run)


class PacedSamples:
    """The grid's timer: the samples due, up to `marks.lead` per call, reading the relays'
    frames before each; never more than `marks.lead` samples ahead of the slowest paced
    relay (the fleet is held until it catches up); slowed down, never skipping a sample,
    when the host cannot keep the wall clock's pace."""

    def __init__(self, daemon: Daemon, node: GridNode, marks: RelayMarks,
                 board: SimulatorBoard, duration: float, status_wait: float) -> None:
        self.daemon = daemon
        self.status_wait = status_wait  # seconds
        self.node = node
        self.marks = marks
        self.board = board
        self.duration = duration
        self.given_up = self.held = 0.0   # seconds: slowed down for the host, held for relays
        self.holds = 0
        self._hold_since: float | None = None
        self._last_warning = -REPORT_EVERY
        self._retry_at = self._gone_at = self._rejoin_at = 0.0
        self.statuses_given_up = 0
        self._excused: dict[str, int] = {}   # relay -> stNum no longer waited for
        self._unheard_since: float | None = None

    def next_deadline(self) -> float:
        """The node's deadlines, with the next sample put off while the fleet is held."""
        node = self.node
        return min(max(node.next_sample(), self._retry_at), node.condition.next_deadline())

    def fire(self, now: float) -> None:
        """Every sample that is due and that pacing allows, up to `lead` of them, sent in
        one batch: behind real time, a relay then wakes once for several samples, and the
        grid makes one send for them. The bound is pacing's own: sample n waits for n - lead,
        which no sample of the batch, unsent, can have let through."""
        node, daemon = self.node, self.daemon
        if now >= self._rejoin_at:  # one look per GONE_EVERY, and only for dropped relays
            self._rejoin_at = now + GONE_EVERY
            if self.marks.dropped:
                self._rejoin()
        frames: list[bytes] = []
        made = 0
        while made < self.marks.lead and node.next_sample() <= now and now >= self._retry_at:
            behind = self.marks.laggards(node.samples_sent)
            if not behind:
                # Every frame the relays sent for the samples they processed was sent by
                # now; it counts at this model instant however late the host delivers it,
                # so a status still on its way through the kernel holds the sample too.
                daemon.receive_waiting(node, now)
                behind = self._unheard(now)
            if behind:
                if made == 0:
                    self._wait_for(behind, now)
                    node.prepare(daemon.utc())  # the model steps while the relays work
                break
            self._release(now)
            lag = now - node.next_sample()
            if lag > MAX_LAG:
                self.given_up += node.rebase(now)
                if now - self._last_warning >= REPORT_EVERY:
                    self._last_warning = now
                    daemon.log.warning("behind real time: slowing the simulation down",
                                       lag_ms=round(lag * 1000, 1),
                                       model_time_s=node.time_s,
                                       seconds_given_up=round(self.given_up, 3))
            out = node.sample(now, daemon.utc())
            made += 1
            frames += out.frames
            daemon.emit(GridOutput(events=out.events))  # logged in model-time order
            if node.time_s >= self.duration:
                daemon.loop.stop()
                break
        if made:
            daemon.emit(GridOutput(frames=frames))
            self.board.tick(node.time_s, daemon.loop.clock())
        daemon.emit(node.poll(now, daemon.utc()))

    def _unheard(self, now: float) -> list[str]:
        """Relays whose last status has not reached the grid yet. One still missing after
        `status_wait` is given up (lost on an impaired port, or refused by the grid's
        subscriber) and counted: the fleet is not held for what will not come."""
        heard = self.node.status_heard
        if self._excused:
            heard = {name: max(n, self._excused.get(name, 0)) for name, n in heard.items()}
        unheard = self.marks.unheard(heard)
        if not unheard:
            self._unheard_since = None
        elif self._unheard_since is None:
            self._unheard_since = now
        elif now - self._unheard_since >= self.status_wait:
            for name in unheard:
                self._excused[name] = self.marks.status_sent(name)
            self.statuses_given_up += len(unheard)
            self._unheard_since, unheard = None, []
        return unheard

    def _wait_for(self, behind: list[str], now: float) -> None:
        """Hold the fleet for relays that have not processed the sample `lead` back."""
        marks = self.marks
        if now >= self._gone_at:  # a stat per relay: not on every poll
            self._gone_at = now + GONE_EVERY
            if gone := marks.gone():
                marks.drop(gone)
                self.daemon.log.info("relays stopped: no longer paced", relays=gone,
                                     model_time_s=round(self.node.time_s, 6))
        if self._hold_since is None:
            self._hold_since, self.holds = now, self.holds + 1
        elif now - self._hold_since >= MAX_HOLD:
            marks.drop(behind)
            self.daemon.log.warning("relays not advancing: no longer paced", relays=behind,
                                    held_s=round(now - self._hold_since, 3),
                                    model_time_s=self.node.time_s)
            self.held, self._hold_since = self.held + now - self._hold_since, now
        self._retry_at = now + HOLD_POLL

    def _rejoin(self) -> None:
        """Pace again the relays no longer paced that run again and have caught up (one
        the fleet started again, one that hung and runs on): from here their outcome is the
        scenario's again, not the host's."""
        if back := self.marks.rejoined(self.node.samples_sent):
            for name in back:
                self._excused.pop(name, None)  # a stNum of its last life: not this one's
            self.daemon.log.info(RELAYS_PACED_AGAIN, relays=back,
                                 model_time_s=round(self.node.time_s, 6))

    def _release(self, now: float) -> None:
        if self._hold_since is not None:
            self.held += now - self._hold_since
            self._hold_since = None
            self.node.rebase(now)  # the hold is the fleet's time, not lag to catch up


def run(args: argparse.Namespace) -> int:
    try:
        grid = load_grid(args.config)
        config = yaml.safe_load(args.config.read_text())
        protection = ProtectionSettings.from_mapping(config["protection"])
        emulation = config.get("emulation") or {}
        lead_ms = float(emulation.get("max_lead_ms", 0.0))
        status_wait_ms = (args.status_wait if args.status_wait is not None
                          else float(emulation.get("status_wait_ms", STATUS_WAIT_MS)))
        programme = Programme.back_to_back(
            [load_scenario(path, grid) for path in args.scenario] if args.scenario
            else [Scenario("steady state", float("inf"))])
        wiring = grid_wiring(load(args.scl), args.ied)
    except (GridConfigError, ScenarioError, SclError, OSError, KeyError, ValueError) as exc:
        raise UsageError(str(exc)) from None
    rate = args.rate or wiring.merging_units[0].stream.smp_rate
    lead = args.lead if args.lead is not None else max(1, int(lead_ms * rate / 1000))
    if lead < 1:
        raise UsageError(f"--lead must be 1 sample or more, not {lead}")
    if status_wait_ms < 0:
        raise UsageError(f"--status-wait cannot be negative, not {status_wait_ms:g} ms")
    units = None
    if args.merging_units is not None:
        units = frozenset(u.strip() for u in args.merging_units.split(","))
        unknown = sorted(units - {mu.name for mu in wiring.merging_units})
        if unknown:
            raise UsageError(f"unknown merging units: {', '.join(unknown)}")
    scenario = programme.cells[0]
    duration = args.duration if args.duration is not None else programme.duration_s
    keys = load_keys(args)
    daemon = Daemon.open(partial(open_link, args), running=GRID_RUNNING, stopped=GRID_STOPPED,
                         ied=args.ied, scenario=scenario.name if len(programme.cells) == 1
                         else f"{len(programme.cells)} scenarios back to back")
    paced = sorted({r for mu in wiring.merging_units
                    if units is None or mu.name in units for r in mu.relays})
    marks = RelayMarks(args.run_dir, paced, rate=round(rate), lead=lead,
                       first_sample=FIRST_SAMPLE)
    daemon.closing(marks.close)
    try:
        node = GridNode(wiring, scenario.build_model(grid), daemon.link.mac, sample_rate=rate,
                        clearing=protection.coordination.clearing, start=daemon.loop.clock(),
                        silent=programme.silenced_relays, simulation=args.simulation,
                        merging_units=units, keys=keys, programme=programme, origins=marks)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    board = SimulatorBoard(board_path(args.run_dir), 1 / rate, lead)
    daemon.closing(board.close)
    schedule = PacedSamples(daemon, node, marks, board, duration, status_wait_ms / 1000)
    board.tick(node.time_s, daemon.loop.clock())  # from here the relays' clocks follow ours
    return daemon.run(
        node, timer=schedule,
        running={"iface": args.iface, "rate": rate, "steps_per_sample": node.steps,
                 "merging_units": len(units) if units is not None else len(wiring.merging_units),
                 "outages": {"lines": list(scenario.line_outages),
                             "sources": list(scenario.source_outages)},
                 "fault": str(scenario.fault) if scenario.fault else None,
                 "fault_inception_s": scenario.fault_inception_s if scenario.fault else None,
                 "lead_samples": lead, "status_wait_ms": status_wait_ms,
                 "paced_relays": marks.paced,
                 "unpaced_relays": marks.missing},
        stopped=lambda wall: {
            "model_time_s": round(node.time_s, 6), "wall_time_s": round(wall, 3),
            "real_time_factor": round(node.time_s / wall, 3) if wall else None,
            "seconds_given_up": round(schedule.given_up, 3),
            "seconds_held": round(schedule.held, 3), "holds": schedule.holds,
            "statuses_given_up": schedule.statuses_given_up,
            "breakers_open": sorted(r for r, closed in node.model.breakers.items()
                                    if not closed)})
