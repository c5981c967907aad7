"""The grid-state publisher without I/O: the grid model on the wire, closing the loop.

Each sample it steps the model by one sample period and sends one SV frame per merging
unit; it publishes the grid condition (breakers, sources) as GOOSE on change and as a
heartbeat; it listens to every relay's status GOOSE and opens a relay's breaker `clearing`
model seconds (t_TR + t_CBop + t_Arc, eq. (1)) after that relay's trip arrives. Model time
advances only by samples, so a late host slows the simulation down but never skips one.
With a programme (ied.grid.programme) it runs its scenarios back to back on one clock.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field, replace

import numpy as np

from ied.data import Data
from ied.goose.pdu import GooseFrame
from ied.goose.publisher import GoosePublisher
from ied.goose.subscriber import GooseSubscriber
from ied.grid.model import GridModel, GridModelError
from ied.grid.programme import SAME_INSTANT_S, Programme
from ied.relay.inbox import StatusOrigins
from ied.runtime.log_events import (
    BreakerOpen,
    CellEnded,
    CellStarted,
    FaultInception,
    GridEvent,
    LogRecord,
    TripReceived,
)
from ied.security.keys import KeyStore
from ied.security.streams import requiring, signing_ring
from ied.simulator.wiring import GridWiring
from ied.supervision import MIN_TAL, Kind
from ied.sv.publisher import SvPublisher

MILLIAMPS_PER_AMP = 1000
FIRST_SAMPLE = 1  # sample n is measured at model time n / rate: the first one after a period
INT32_MAX = 2**31 - 1


@dataclass(slots=True)
class GridOutput:
    """What one input produced: frames to send, then what happened to the grid."""

    frames: list[bytes] = field(default_factory=list)
    events: list[GridEvent] = field(default_factory=list)

    def records(self) -> Iterator[LogRecord]:
        return map(GridEvent.record, self.events)


class GridNode:
    def __init__(self, wiring: GridWiring, model: GridModel, src_mac: bytes, *,
                 sample_rate: float, clearing: float, start: float,
                 silent: frozenset[str] = frozenset(), simulation: bool = False,
                 merging_units: frozenset[str] | None = None,
                 keys: KeyStore | None = None, programme: Programme | None = None,
                 origins: StatusOrigins | None = None) -> None:
        """`model` is the first (or only) scenario's; `programme`, the scenarios to run back
        to back from it, each cell's start and end logged.
        `merging_units` limits the SV streams sent to those named (None: all of them).
        `keys` (a key file's): the streams it lists are signed (merging units, the grid
        condition) or must carry a valid tag (the relays' trips), as
        ied.security.streams says. `origins` says on which sample a relay made its trip:
        the breaker's clearing time then counts from `lead` - 1 samples after it, whenever
        the frame came within the lead (ied.relay.inbox takes the relays' statuses alike)."""
        self.wiring = wiring
        self.origins = origins
        self.model = model
        self.rate = sample_rate
        self.clearing = clearing
        self.silent = silent
        self.steps = model.steps_per_sample(sample_rate)
        index = {name: i for i, name in enumerate(model.relay_names)}
        # Sample n is measured at model time n / rate (after one period's steps), and
        # carries smpCnt n: the relays' sample clocks then read model time.
        self._channels = [(SvPublisher(replace(mu.stream, smp_rate=round(sample_rate)), src_mac,
                                       simulation=simulation, announce_rate=True,
                                       first_sample=FIRST_SAMPLE,
                                       keys=signing_ring(mu.stream, keys)),
                           [index[r] for r in mu.relays]) for mu in wiring.merging_units
                          if merging_units is None or mu.name in merging_units]
        self.condition = GoosePublisher(wiring.condition, src_mac, simulation=simulation,
                                        min_tal=MIN_TAL,
                                        keys=signing_ring(wiring.condition, keys))
        self.trips_in = GooseSubscriber([requiring(t.stream, keys) for t in wiring.trips],
                                        simulation_mode=simulation, keys=keys)
        self._trip_of = {t.stream.gocb_ref: t for t in wiring.trips}
        self._start = start
        self._samples = 0
        self._openings: dict[str, float] = {}   # relay -> model time its breaker opens
        # relay -> highest stNum of its status heard, for every relay whose status it hears
        self.status_heard: dict[str, int] = {t.relay: 0 for t in wiring.trips}
        self._published: tuple[Data, ...] | None = None
        self.programme = programme
        self._cell = 0
        self._resting = False      # between a cell's end and the next one's start
        self._cell_began = start   # the wall clock at the cell's start
        self._cell_heard: dict[str, int] = {}  # status_heard when the cell began
        self.time_s = model.time_s  # the model instant of the last sample sent
        self._prepared: GridOutput | None = None      # the next sample, made ahead

    # -- schedule -----------------------------------------------------------------------

    @property
    def samples_sent(self) -> int:
        return self._samples

    def next_sample(self) -> float:
        return self._start + self._samples / self.rate

    def next_deadline(self) -> float:
        """The relays' staleness is theirs to report: no TAL timers here."""
        return min(self.next_sample(), self.condition.next_deadline())

    def rebase(self, now: float) -> float:
        """Shift the schedule so the next sample is due now; returns the time given up."""
        lag = now - self.next_sample()
        if lag > 0:
            self._start += lag
        return max(lag, 0.0)

    # -- what it shows -------------------------------------------------------------------

    def condition_values(self) -> tuple[Data, ...]:
        closed = self.model.breakers
        sources = self.model.sources_in_service
        return (tuple(Data("boolean", closed[b]) for b in self.wiring.breakers)
                + tuple(Data("boolean", sources[s]) for s in self.wiring.sources))

    # -- inputs --------------------------------------------------------------------------

    def start(self, now: float, utc: float) -> GridOutput:
        out = GridOutput()
        if self.programme is not None:
            self._cell_began = now
            out.events.append(self._cell_started())
        self._publish(out, now, utc)
        return out

    def prepare(self, utc: float) -> None:
        """Make the next sample's frames ahead of its send: the model step and the merging
        units' frames, the grid's work on the critical path of a paced fleet, done while it
        waits for the relays. The step needs nothing they may still send: a trip heard
        before the send is judged at the send, after the step, as when the step waits for
        it. The first sample of a programme's next cell is not made ahead: the cell begins
        once the statuses sent before it are heard (they belong to the last cell)."""
        if self._prepared is not None or self._cell_due():
            return
        out = GridOutput()
        model = self.model
        fault_before = model.fault
        measured = model.advance(self.steps)
        if fault_before is None and model.fault is not None:
            out.events.append(FaultInception(model.time_s, str(model.fault)))
        # One numpy pass for every channel, then Python ints: indexing and rounding numpy
        # scalars one by one cost more than the model step. np.rint rounds half to even,
        # as round() does; 9-2LE INT32 channels saturate, never wrap.
        scaled = measured.relay_current * MILLIAMPS_PER_AMP
        if not np.isfinite(scaled).all():
            raise GridModelError(f"the model's currents are not finite at {model.time_s} s")
        milliamps = np.clip(np.rint(scaled), -INT32_MAX, INT32_MAX).astype(np.int64).tolist()
        for publisher, indices in self._channels:
            frame = publisher.sample(tuple(milliamps[i] for i in indices), utc=utc)
            if frame is not None:
                out.frames.append(frame)
        self._prepared = out

    def sample(self, now: float, utc: float) -> GridOutput:
        """Advance the model by one sample period (unless `prepare` did) and send the
        merging units' frames; breakers whose opening is due open after the step."""
        opening = self._next_cell(now, utc) if self.programme is not None else None
        self.prepare(utc)
        out, self._prepared = self._prepared, None
        assert out is not None, "no sample made after its cell began"
        if opening is not None:
            out.frames[:0], out.events[:0] = opening.frames, opening.events
        model = self.model
        self.time_s = model.time_s
        # by name: two trips heard in one sample came in the order the host ran their relays
        due = sorted(r for r, at in self._openings.items() if at <= model.time_s)
        for relay in due:
            del self._openings[relay]
            model.open_breaker(relay)
            out.events.append(BreakerOpen(model.time_s, relay))
        self._samples += 1
        if due:
            self._publish(out, now, utc)
        if self.programme is not None:
            self._end_cell(out, now)
        return out

    # -- a programme's cells -------------------------------------------------------------

    def _cell_started(self) -> CellStarted:
        assert self.programme is not None
        cell = self.programme.cells[self._cell]
        start = self.programme.starts[self._cell]
        return CellStarted(self.model.time_s, self._cell, cell.name, cell.line_outages,
                           cell.source_outages, None if cell.fault is None else str(cell.fault),
                           None if cell.fault is None else start + cell.fault_inception_s)

    def _end_cell(self, out: GridOutput, now: float) -> None:
        """At the cell's end: what it left open, then the rest without its fault."""
        assert self.programme is not None
        model = self.model
        if self._resting or model.time_s < self.programme.end_s(self._cell) - SAME_INSTANT_S:
            return
        out.events.append(CellEnded(
            model.time_s, self._cell, self.programme.cells[self._cell].name,
            tuple(sorted(r for r, closed in model.breakers.items() if not closed)),
            round(now - self._cell_began, 6)))
        self._resting = True
        if self._cell + 1 < len(self.programme.cells):
            model.clear_fault()  # the last keeps it, for a run past its end (--duration)

    def _cell_due(self) -> bool:
        """Whether the next sample to send is the first of a programme's next cell (judged
        on the last sample sent: a sample made ahead is still the last cell's)."""
        programme, cell = self.programme, self._cell + 1
        return (programme is not None and self._resting and cell < len(programme.cells)
                and self.time_s >= programme.starts[cell] - SAME_INSTANT_S)

    def _next_cell(self, now: float, utc: float) -> GridOutput | None:
        """At the next cell's start: its steady state, every breaker of it closed, on the
        same clock; the condition is published before the cell's first sample."""
        programme = self.programme
        assert programme is not None
        if not self._cell_due():
            return None
        cell = self._cell + 1
        self.model = programme.cells[cell].build_model(self.model.grid, programme.starts[cell])
        self._openings.clear()
        self._cell_heard = dict(self.status_heard)
        self._cell, self._resting, self._cell_began = cell, False, now
        out = GridOutput()
        out.events.append(self._cell_started())
        self._publish(out, now, utc)
        return out

    def poll(self, now: float, utc: float) -> GridOutput:
        out = GridOutput()
        out.frames += self.condition.poll(now, utc)
        return out

    def receive(self, frame: bytes, now: float, utc: float) -> GridOutput:
        """A relay's trip GOOSE schedules its breaker's opening (`utc` judges its tag's key;
        the condition is published when the breaker opens, at a sample)."""
        out = GridOutput()
        for event in self.trips_in.receive(frame, now, utc):
            if event.kind == Kind.RESTART and event.stream in self._trip_of:
                # a relay started again counts its states from 1: each is news, and this
                # cell's (the accepted event that follows sets what was heard)
                relay = self._trip_of[event.stream].relay
                self.status_heard[relay] = self._cell_heard[relay] = 0
                continue
            if event.kind != Kind.ACCEPTED or not isinstance(event.message, GooseFrame):
                continue
            trip = self._trip_of[event.message.pdu.gocb_ref]
            st_num = event.message.pdu.st_num
            self.status_heard[trip.relay] = max(self.status_heard.get(trip.relay, 0), st_num)
            if st_num <= self._cell_heard.get(trip.relay, 0):
                continue  # a state from before the cell began: its trip was the last cell's
            values = event.message.pdu.all_data
            if trip.trip_entry >= len(values) or not values[trip.trip_entry].value:
                continue
            relay = trip.relay
            if relay in self.silent or relay in self._openings:
                continue
            if not self.model.breaker_closed(relay):
                continue
            opens_at = self._decided_at(relay, st_num) + self.clearing
            self._openings[relay] = opens_at
            out.events.append(TripReceived(self.time_s, relay, opens_at))
        return out

    def _decided_at(self, relay: str, st_num: int) -> float:
        """The model instant a trip counts as heard at: `lead` - 1 samples after the sample
        the relay made it on, which pacing lets no later sample be made before; the last
        sample's instant when that is not known or already past. With a lead of 1 both are
        the last sample."""
        time_s = self.time_s
        located = self.origins.locate(relay, st_num) if self.origins is not None else None
        if located is None:
            return time_s
        smp_cnt, lead = located
        back = (round(time_s * self.rate) - smp_cnt) % round(self.rate)
        return max(time_s, time_s + (lead - 1 - back) / self.rate)

    def _publish(self, out: GridOutput, now: float, utc: float) -> None:
        values = self.condition_values()
        if values != self._published:
            self._published = values
            out.frames.append(self.condition.change(values, now, utc))
