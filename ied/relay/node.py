"""One relay IED without I/O: frames in, frames and decisions out.

It joins the pieces the SCL wiring names: a GOOSE subscriber for the neighbours' status and
the grid condition, an SV subscriber for its own current, the Fig. 7 machine, and a GOOSE
publisher for its own status (pickup, direction, trip, active group, health). Every status
change is published at once; a trip is one of them. A neighbour's status is taken at a
sample, the one it belongs to (ied.relay.inbox), so every reaction to it is made while a
sample is processed.

Two clocks: the communication runs on `now` (monotonic, for retransmissions and TAL) and
`utc` (POSIX, for GOOSE `t` and the validity of IEC 62351-6 keys); the protection runs
on the sample clock of its merging unit (smpCnt at the announced or configured rate), as a
sample-synchronous relay does. The
neighbour window and dt then elapse in the grid's time, so a simulator that falls behind the
wall clock slows the protection down with it instead of breaking its selectivity.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from functools import cache, partial
from typing import Any

from ied._accel import fast
from ied.data import Data
from ied.ethernet import frame_ethertype
from ied.goose.pdu import GooseFrame
from ied.goose.publisher import GoosePublisher
from ied.goose.stream import GOOSE_ETHERTYPE
from ied.goose.subscriber import GooseSubscriber
from ied.protection import events as pe
from ied.protection.groups import GridCondition, SettingGroups
from ied.protection.machine import RelayMachine, State
from ied.protection.settings import ProtectionSettings
from ied.relay.inbox import NeighbourInbox, StatusOrigins
from ied.relay.silence import SilentWindow
from ied.relay.wiring import MILLIAMPS, RelayWiring
from ied.runtime.log_events import (
    DECISION,
    RELAY_SILENT,
    RELAY_SPEAKING,
    SUPERVISION,
    LogRecord,
    decision_record,
    supervision_record,
)
from ied.runtime.pacing import MARK_SIZE, note_origin
from ied.security.extension import verify
from ied.security.keys import KeyStore
from ied.security.streams import requiring, signing_ring, stream_name
from ied.supervision import MIN_TAL, SV_LOSS_TIMEOUT, Kind, Reason, WireEvent
from ied.sv.pdu import SvFrame
from ied.sv.stream import SV_ETHERTYPE
from ied.sv.subscriber import SvSubscriber

DIRECTION_UNKNOWN, DIRECTION_FORWARD, DIRECTION_BACKWARD = 0, 1, 2
HEALTH_OK, HEALTH_WARNING, HEALTH_ALARM = 1, 2, 3
QUALITY_VALIDITY_MASK = 0x3  # 9-2LE quality bits 0-1: 00 good


@dataclass(slots=True)
class Output:
    """What one input produced: frames to send, protection decisions, wire events, and
    other lines for the log."""

    frames: list[bytes] = field(default_factory=list)
    decisions: list[pe.Decision] = field(default_factory=list)
    wire: list[WireEvent] = field(default_factory=list)
    notes: list[LogRecord] = field(default_factory=list)

    def records(self) -> Iterator[LogRecord]:
        """What to log once the frames are sent: the notes, the decisions, then the wire
        events (rejected frames at debug level)."""
        yield from self.notes
        for decision in self.decisions:
            yield LogRecord("info", DECISION, partial(decision_record, decision))
        for wire in self.wire:
            yield LogRecord("debug" if wire.kind == "rejected" else "info", SUPERVISION,
                            partial(supervision_record, wire))


class SampleGate:
    """The relay's sample clock and current, and whether a sample could change anything
    else: `pickup_a` is the active pickup while the machine is idle with no group pending
    and the current not lost, else None. A sample at or below it, of good quality, only
    moves the clock and the current, so the C rest taker (`at_rest_taker`) takes it without
    the machine; `unsynced` says the machine has not yet been told the latest current. The
    taker (ied/_fastgoose.c) reads and writes these slots by name; `utc` is read only by
    the taker's tag check (in Python)."""

    __slots__ = ("channel", "clock_rate", "count", "current", "last_smp_cnt", "mark",
                 "model_hint", "now", "pickup_a", "rate", "time", "unsynced", "utc")

    def __init__(self, channel: int, rate: int) -> None:
        self.channel = channel
        self.rate = rate                       # the configured smpRate, if none is announced
        self.clock_rate: int | None = None     # the rate of the first sample: the clock's
        self.count = 0                         # smpCnt of the first sample + samples since
        self.last_smp_cnt: int | None = None
        self.time = 0.0                        # the protection's clock, seconds
        self.current = 0.0                     # amperes, signed
        self.pickup_a: float | None = None
        self.unsynced = False
        self.mark: Any = None                  # a writable buffer for the progress mark
        self.now = 0.0                         # the wake-up's communication clock reading
        self.utc = 0.0                         # and its UTC reading, for keys' validity
        # The grid's model time about now, for a relay started while the grid runs (one the
        # fleet restarted): smpCnt wraps every second, and this gives the whole seconds.
        self.model_hint: float | None = None

    def advance(self, smp_cnt: int, announced_rate: int | None) -> None:
        """One more sample on the clock (what the C taker does alike). The clock keeps the
        rate of its first sample: a stream's smpRate is fixed, and one a damaged frame
        announces must not turn the protection's clock back."""
        if self.clock_rate is None:
            self.clock_rate = announced_rate or self.rate
        rate = self.clock_rate
        if self.last_smp_cnt is None:  # the clock starts at the first sample's instant
            # (the C taker never takes a first sample: it needs pickup_a, set after one)
            self.count = smp_cnt
            if self.model_hint is not None:
                self.count += rate * round(self.model_hint - smp_cnt / rate)
        else:
            self.count += (smp_cnt - self.last_smp_cnt) % rate or rate
        self.last_smp_cnt = smp_cnt
        self.time = self.count / rate


NOTHING = Output()  # what a frame that changes nothing produces; never added to


@cache
def status_data(key: tuple[bool, int, bool, int, int]) -> tuple[Data, ...]:
    """The status dataset's entries: pickup, direction, trip, active group, health. A relay
    has a few dozen distinct statuses, so each is built once (Data values are immutable)."""
    pickup, direction, trip, group, health = key
    return (Data("boolean", pickup), Data("integer", direction), Data("boolean", trip),
            Data("integer", group), Data("integer", health))


class RelayNode:
    def __init__(self, wiring: RelayWiring, groups: SettingGroups,
                 settings: ProtectionSettings, src_mac: bytes, *,
                 simulation: bool = False, keys: KeyStore | None = None,
                 silent: Sequence[SilentWindow] = (),
                 origins: StatusOrigins | None = None) -> None:
        """`keys` (a key file's): the streams it lists are signed (the status) or must
        carry a valid tag (everything subscribed), as ied.security.streams says. In the
        `silent` windows of model time the relay is failed silent (ied.relay.silence).
        `origins` says on which sample a neighbour's status was made (ied.relay.inbox)."""
        self.wiring = wiring
        self.machine = RelayMachine(wiring.name, wiring.roles, groups, settings)
        self._neighbours = {n.stream.gocb_ref: n for n in wiring.neighbours}
        streams = [n.stream for n in wiring.neighbours]
        if wiring.grid is not None:
            streams.append(wiring.grid.stream)
        self.goose_in = GooseSubscriber([requiring(s, keys) for s in streams],
                                        simulation_mode=simulation, keys=keys)
        self.sv_in = SvSubscriber([requiring(wiring.measurement.stream, keys)],
                                  simulation_mode=simulation, min_loss_timeout=SV_LOSS_TIMEOUT,
                                  keys=keys)
        self.publisher = GoosePublisher(wiring.status, src_mac, simulation=simulation,
                                        min_tal=MIN_TAL,
                                        keys=signing_ring(wiring.status, keys))
        self._stale: set[str] = set()
        self._current_lost = True
        self.gate = SampleGate(wiring.measurement.channel, wiring.measurement.stream.smp_rate)
        # the progress mark, also where each status's sample is noted for the neighbours;
        # a daemon puts its shared-memory file here (ied.runtime.pacing)
        self.gate.mark = bytearray(MARK_SIZE)
        self.origins = origins
        self.inbox = NeighbourInbox()
        self._heard: dict[str, bool] = {}  # each neighbour's pickup, as last put in the inbox
        self._at_sample = False  # a sample was taken since the last _publish
        mu = wiring.measurement.stream
        self._rest_state = self.sv_in.by_address[(mu.dst_mac, mu.appid)][mu.sv_id]
        self._rest_stream = (mu.dst_mac + mu.appid.to_bytes(2, "big")
                             + mu.conf_rev.to_bytes(4, "big") + mu.sv_id.encode("ascii"))
        self._published: tuple[bool, int, bool, int, int] | None = None
        self.silent = tuple(silent)
        self._silenced = False
        # until the last window's end every sample comes to Python, so an edge is seen
        self._silent_until = max((w.end_s for w in self.silent if w.end_s is not None),
                                 default=None)

    # -- what the relay shows ---------------------------------------------------------

    def health(self) -> int:
        if self._current_lost:
            return HEALTH_ALARM
        return HEALTH_WARNING if self._stale else HEALTH_OK

    def _status_key(self) -> tuple[bool, int, bool, int, int]:
        """(pickup, direction, trip, active group, health): cheap to compare per sample."""
        m = self.machine
        direction = DIRECTION_UNKNOWN
        if m.picked_up:
            direction = DIRECTION_FORWARD if self.gate.current > 0 else DIRECTION_BACKWARD
        return m.picked_up, direction, m.tripped, m.active_group.number, self.health()

    def status(self) -> dict[str, Any]:
        """A read-only snapshot for the local status query."""
        m = self.machine
        return {
            "relay": self.wiring.name, "state": m.state.name, "picked_up": m.picked_up,
            "tripped": m.tripped, "active_group": m.active_group.number,
            "condition": m.condition.to_dict(),
            "pickup_a": m.active_group.pickup_a, "current_a": self.gate.current,
            "sample_time_s": self.gate.time,
            "health": self.health(), "silent": self._silenced,
            "stale_streams": sorted(self._stale),
            "unheard_streams": self.goose_in.unheard(),
            "neighbours_picked_up": list(m.neighbours_picked_up),
            "neighbour_statuses_late": self.inbox.late,
            "stNum": self.publisher.pdu.st_num if self.publisher.pdu else None,
            "counters": {"goose": self.goose_in.counts, "sv": self.sv_in.counts},
        }

    def authenticated(self) -> list[str]:
        """The streams whose frames carry a tag here: the signed status, and every
        subscribed stream that requires one."""
        subscribed = [*self.goose_in.streams(), self._rest_state.config]
        return sorted({*(stream_name(c) for c in subscribed if c.security_required),
                       *([self.wiring.status.gocb_ref] if self.publisher.keys else [])})

    @property
    def last_smp_cnt(self) -> int | None:
        """smpCnt of the last sample the protection has run on (None before the first)."""
        return self.gate.last_smp_cnt

    @property
    def status_sent(self) -> int:
        """stNum of the last status GOOSE sent (0 before the first): the simulator waits
        until it has heard it (ied.runtime.pacing)."""
        return self.publisher.pdu.st_num if self.publisher.pdu else 0

    def at_rest_taker(self) -> Callable[[bytes], bool | None] | None:
        """A C callable that takes an at-rest sample (True) at `gate.now`, or leaves the
        frame (None) for `receive`; None where C does not run. For RawLink's
        recv_absorbing: a relay at rest then wakes without running Python per frame. On a
        merging-unit stream that requires a tag, the taker calls the reference's tag
        check (ied.security.extension.verify) on each sample it would take, and leaves
        one whose tag fails to `receive`, which rejects it with the reason. The key's
        validity is judged at `gate.utc`, the wake-up's UTC reading."""
        if fast is None:
            return None
        sv = self.sv_in
        config = self._rest_state.config
        check: Callable[[bytes], str | None] | None = None
        if config.security_required:
            ring, gate = sv.key_ring(config.sv_id), self.gate

            def tag_check(frame: bytes) -> str | None:
                return verify(frame, ring, gate.utc)

            check = tag_check
        taker: Callable[[bytes], bool | None] = fast.rest_taker(
            self._rest_state, sv.counts_by_key, sv.simulation_mode, self.gate,
            self._rest_stream, check)
        return taker

    # -- inputs -----------------------------------------------------------------------

    def start(self, now: float, utc: float) -> Output:
        out = Output()
        self._publish(out, now, utc)
        return out

    def next_deadline(self) -> float:
        """Wall-clock deadlines only: the machine's timers run on samples."""
        return min(self.publisher.next_deadline(), self.goose_in.next_deadline(),
                   self.sv_in.next_deadline())

    def receive(self, frame: bytes, now: float, utc: float) -> Output:
        """One frame in, the reference way (an at-rest sample the C taker took never comes
        here). NOTHING for a frame that is neither SV nor GOOSE."""
        if len(frame) < 18:
            return NOTHING
        kind = frame_ethertype(frame)
        if kind == SV_ETHERTYPE:
            events, handle = self.sv_in.receive(frame, now, utc), self._on_sv
        elif kind == GOOSE_ETHERTYPE:
            events, handle = self.goose_in.receive(frame, now, utc), self._on_goose
        else:
            return NOTHING
        out = Output()
        # a rejected frame changes nothing: only counted (a flood), no sync, no publish
        changes = any(event.kind != Kind.REJECTED for event in events)
        if changes:
            self._sync(out)
        for event in events:
            handle(event, now, out)
        if changes:
            self._publish(out, now, utc)
        return out

    def poll(self, now: float, utc: float) -> Output:
        out = Output()
        self._sync(out)
        for event in self.goose_in.poll(now):
            self._on_goose(event, now, out)
        for event in self.sv_in.poll(now):
            self._on_sv(event, now, out)
        retransmitted = self.publisher.poll(now, utc)
        self._publish(out, now, utc)
        if not self._silenced:
            out.frames += retransmitted
        return out

    # -- internals --------------------------------------------------------------------

    def _sync(self, out: Output) -> None:
        """Tell the machine the latest at-rest current before anything else reaches it
        (at rest that decides nothing: it only changes what its guards see next)."""
        gate = self.gate
        if gate.unsynced:
            gate.unsynced = False
            out.decisions += self.machine.current(gate.current, gate.time)

    def _on_sv(self, event: WireEvent, now: float, out: Output) -> None:
        """The reference for the C taker (ied/_fastgoose.c) on the samples it takes."""
        if event.kind != Kind.ACCEPTED:
            if event.reason != Reason.NOT_SUBSCRIBED:
                out.wire.append(event)
            if event.kind == Kind.STALE:
                self._current_lost = True
            return
        if not isinstance(event.message, SvFrame):
            return
        gate = self.gate
        for asdu in event.message.asdus:  # noASDU > 1: every sample, in order, at its time
            if len(asdu.samples) <= gate.channel:
                continue
            gate.advance(asdu.smp_cnt, asdu.smp_rate)
            self._at_sample = True
            if self.inbox.pending:
                for name, picked in self.inbox.take(gate.count):
                    out.decisions += self.machine.neighbour(name, picked, gate.time)
            value, quality = asdu.samples[gate.channel]
            if quality & QUALITY_VALIDITY_MASK:
                out.decisions += self.machine.poll(gate.time)
                continue  # invalid or questionable: a relay does not act on it
            self._current_lost = False
            gate.current = value * MILLIAMPS
            out.decisions += self.machine.current(gate.current, gate.time)

    def _on_goose(self, event: WireEvent, now: float, out: Output) -> None:
        if event.kind != Kind.ACCEPTED:
            if event.reason != Reason.NOT_SUBSCRIBED:
                out.wire.append(event)
            if event.kind == Kind.STALE and event.stream is not None:
                self._stale.add(event.stream)
                neighbour = self._neighbours.get(event.stream)
                if neighbour is not None:
                    self._hear(neighbour.name, False, None)
            return
        frame = event.message
        assert isinstance(frame, GooseFrame)
        ref = frame.pdu.gocb_ref
        self._stale.discard(ref)
        values = frame.pdu.all_data
        neighbour = self._neighbours.get(ref)
        if neighbour is not None:
            if neighbour.pickup_entry < len(values):
                self._hear(neighbour.name, bool(values[neighbour.pickup_entry].value),
                           frame.pdu.st_num)
            return
        grid = self.wiring.grid
        if (grid is not None and ref == grid.stream.gocb_ref
                and event.reason != Reason.RETRANSMISSION):
            def off(entry: int) -> bool:
                return entry < len(values) and values[entry].value is False
            # A line is out of service once every breaker on it is open. With one end
            # open it is still live from the other, and may still carry a fault: a
            # failed relay's line (Table V) keeps the group of the condition before.
            closed_lines = {line for entry, line, _ in grid.breakers if not off(entry)}
            condition = GridCondition.of(
                {line for _, line, _ in grid.breakers if line not in closed_lines},
                {source for entry, source in grid.sources if off(entry)})
            open_breakers = frozenset(relay for entry, _, relay in grid.breakers if off(entry))
            out.decisions += self.machine.grid_condition(condition, self.gate.time,
                                                         open_breakers)

    def _hear(self, name: str, picked: bool, st_num: int | None) -> None:
        """A neighbour's pickup into the inbox, for the sample it belongs to; one that
        repeats what the inbox last had from it (a retransmission) changes nothing."""
        if self._heard.get(name) is picked:
            return
        self._heard[name] = picked
        gate = self.gate
        origin = (self.origins.locate(name, st_num)
                  if self.origins is not None and st_num is not None else None)
        self.inbox.put(name, picked,
                       count=gate.count if gate.last_smp_cnt is not None else None,
                       last_smp_cnt=gate.last_smp_cnt, rate=gate.clock_rate, origin=origin)

    def _silence(self, out: Output) -> bool:
        """Whether the sample clock is in a silent window now; its edges go to the log."""
        time_s = self.gate.time
        silent = any(w.covers(time_s) for w in self.silent)
        if silent != self._silenced:
            self._silenced = silent
            self._published = None  # on leaving: the state goes out at this sample
            out.notes.append(LogRecord("info", RELAY_SILENT if silent else RELAY_SPEAKING,
                                       partial(dict, time=time_s)))
        if silent:
            out.decisions.clear()  # a failed relay's decisions reach nobody
        return silent

    def _publish(self, out: Output, now: float, utc: float) -> None:
        at_sample, self._at_sample = self._at_sample, False
        m = self.machine
        at_rest = (m.state is State.IDLE and m.pending_group is None and not self._current_lost
                   and not self.inbox.pending)
        if self._silent_until is not None and self._silent_until > self.gate.time:
            at_rest = False
        self.gate.pickup_a = m.active_group.pickup_a if at_rest else None
        if self.silent and self._silence(out):
            return
        key = self._status_key()
        if key != self._published:
            self._published = key
            out.frames.append(self.publisher.change(status_data(key), now, utc))
            gate = self.gate
            if gate.last_smp_cnt is not None and gate.clock_rate is not None:
                # Before it is sent: neighbours look. One made between samples (on a grid
                # condition, a timer) belongs to the next: this sample's mark may already
                # have let the simulator run lead samples past this one.
                made_on = (gate.last_smp_cnt if at_sample
                           else (gate.last_smp_cnt + 1) % gate.clock_rate)
                note_origin(gate.mark, self.status_sent, made_on)
