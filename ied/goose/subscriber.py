"""GOOSE subscriber (sans-I/O): demultiplexing and per-stream supervision.

A frame belongs to a stream only if dst MAC, APPID and gocbRef all match a configuration.
Then datSet, confRev and numDatSetEntries are checked, and the stNum/sqNum sequence is
supervised. Counters run 1..2^32-1 and wrap to 1, so "ahead" and "behind" are distances on
that cycle (ahead: less than half of it forward):

  stNum         sqNum      t          meaning             outcome
  same          -          older      replay / rollback   rejected
  same          ahead      not older  retransmission      accepted
  same          not ahead  newer      publisher restart   accepted + restart event
  same          same       same       duplicate           rejected
  same          behind     same       out of order        rejected
  ahead         -          older      replay (older t)    rejected
  last + 1      -          not older  new state           accepted
  ahead by > 1  -          not older  missed change(s)    accepted + missed-change event
  behind        -          newer      publisher restart   accepted + restart event
  behind        -          not newer  replay / rollback   rejected

TAL expiry is driven by `poll(now)` at `next_deadline()`, so "stale" is raised by a timer,
not only when a frame arrives. Simulation frames (S-bit or PDU field) are accepted only by a
subscriber in simulation mode. A stream whose config requires security accepts only frames
with a valid IEC 62351-6 tag (ied.security) under its keys valid at the `utc` that
`receive` is given; each failure has its reason.

A byte-for-byte copy of a stream's last accepted frame is a duplicate whatever else the
checks would look at (the same stNum, sqNum and `t`, and every field that was accepted), so
`receive` counts it so without decoding it: a flood of one captured frame costs a lookup per
frame. Streams that require a tag are left out, since a key can expire under the same bytes.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from ied._accel import fast
from ied.ber import DecodeError
from ied.ethernet import parse_header
from ied.goose.pdu import GooseFrame, decode_frame_fast, decode_pdu
from ied.goose.publisher import COUNTER_MAX
from ied.goose.stream import GOOSE_ETHERTYPE, GooseStreamConfig
from ied.security.keys import KeyStore
from ied.supervision import FrameSubscriber, Kind, Reason, WireEvent, new_event

_HALF_CYCLE = COUNTER_MAX // 2


def _ahead(last: int, value: int) -> int:
    """Steps forward from `last` to `value` on the counter cycle 1..COUNTER_MAX."""
    return (value - last) % COUNTER_MAX


@dataclass(slots=True)
class GooseStreamState:
    """One subscribed stream's supervision state; goose_supervise (ied/_fastgoose.c) reads
    and writes these fields by name."""

    config: GooseStreamConfig
    st_num: int | None = None
    sq_num: int = 0
    t: float = 0.0
    deadline: float = float("inf")
    stale: bool = False
    copy: bytes | None = None  # its last accepted frame, where the subscriber keeps it


class GooseSubscriber(FrameSubscriber):
    STALE_REASON = Reason.TAL_EXPIRED
    by_address: dict[tuple[bytes, int], dict[str, GooseStreamState]]

    def __init__(self, streams: Iterable[GooseStreamConfig], *, simulation_mode: bool = False,
                 keys: KeyStore | None = None):
        super().__init__(keys)
        self.simulation_mode = simulation_mode
        self._copies: dict[bytes, GooseStreamState] = {}  # last accepted frame -> its stream
        for config in streams:
            self.add_stream(config)

    def add_stream(self, config: GooseStreamConfig) -> None:
        old = self.by_address.get((config.dst_mac, config.appid), {}).get(config.gocb_ref)
        if old is not None and old.copy is not None:  # a new state: its old frame no copy
            del self._copies[old.copy]
        self._register((config.dst_mac, config.appid), config.gocb_ref, GooseStreamState(config))
        if config.security_required:
            self._require_authentication(config.gocb_ref)


    def streams(self) -> list[GooseStreamConfig]:
        return [s.config for group in self.by_address.values() for s in group.values()]

    def unheard(self) -> list[str]:
        """The subscribed streams no frame has been accepted from yet."""
        return sorted(ref for g in self.by_address.values() for ref, s in g.items()
                      if s.st_num is None)

    def is_stale(self, gocb_ref: str) -> bool:
        return any(s.stale or s.st_num is None for g in self.by_address.values()
                   for ref, s in g.items() if ref == gocb_ref)

    decode_fast = staticmethod(decode_frame_fast)

    def receive(self, frame: bytes, now: float, utc: float | None = None) -> list[WireEvent]:
        """As FrameSubscriber.receive, and a copy of a stream's last accepted frame is a
        duplicate without decoding. An accepted frame costs one Python frame here and one in
        `supervise`: it is often the first work of a process woken from idle, where each
        costs microseconds (the GOOSE round trip of `ied bench latency`)."""
        events: list[WireEvent] = []
        whole = type(frame) is bytes  # a bytearray or memoryview may change: no copy kept
        if whole:
            state = self._copies.get(frame)
            if state is not None:  # the last accepted frame again: what supervise would say
                self._counter.add(events, WireEvent(
                    Kind.REJECTED, Reason.DUPLICATE, state.config.gocb_ref, now,
                    f"stNum {state.st_num} sqNum {state.sq_num}"))
                return events
        decoded = self.decode_fast(frame)
        if decoded is None:
            self.receive_undecoded(frame, now, utc, events)
        else:
            self.supervise(decoded, now, events)
        if events and events[-1].kind == Kind.ACCEPTED:  # an accepted event comes last
            header, pdu = events[-1].message
            state = self.by_address[(header.dst or b"", header.appid)][pdu.gocb_ref]
            if state.copy is not None:  # the frame before is no copy of the last now
                del self._copies[state.copy]
            if whole and not state.config.security_required:
                state.copy = frame
                self._copies[frame] = state
            else:
                state.copy = None
        return events

    def receive_l2(self, dst: bytes | None, src: bytes | None, rest: bytes, now: float,
                   events: list[WireEvent], utc: float | None = None) -> None:
        add = self._counter.add
        try:
            header = parse_header(dst, src, rest)
        except DecodeError as exc:
            add(events, WireEvent(Kind.REJECTED, exc.reason, None, now, str(exc)))
            return
        if header.ethertype != GOOSE_ETHERTYPE:
            add(events, WireEvent(Kind.REJECTED, Reason.NOT_GOOSE, None, now))
            return
        if (header.dst or b"", header.appid) not in self.by_address:
            add(events, WireEvent(Kind.REJECTED, Reason.NOT_SUBSCRIBED, None, now))
            return
        try:
            pdu = decode_pdu(rest, header.apdu_start, header.apdu_stop)
        except DecodeError as exc:
            add(events, WireEvent(Kind.REJECTED, exc.reason, None, now, str(exc)))
            return
        state = self.by_address[(header.dst or b"", header.appid)].get(pdu.gocb_ref)
        if (state is not None and state.config.security_required
                and self._unauthentic(rest, header, pdu.gocb_ref, now, utc, events)):
            return
        self.supervise(GooseFrame(header, pdu), now, events)

    def supervise(self, message: GooseFrame, now: float, events: list[WireEvent]) -> None:
        """Demultiplex and supervise one decoded frame: in C where built, else (and for
        counters beyond 64 bits) the reference below."""
        if fast is None or fast.goose_supervise(self.by_address, self.counts_by_key,
                                                self.simulation_mode, message, now,
                                                events) is None:
            self.supervise_reference(message, now, events)

    def supervise_reference(self, message: GooseFrame, now: float, events: list[WireEvent]) -> None:
        """The decisions goose_supervise (ied/_fastgoose.c) must make alike."""
        add = self._counter.add
        header, pdu = message
        group = self.by_address.get((header.dst or b"", header.appid))
        if group is None:
            add(events, WireEvent(Kind.REJECTED, Reason.NOT_SUBSCRIBED, None, now))
            return
        state = group.get(pdu.gocb_ref)
        if state is None:
            add(events, WireEvent(Kind.REJECTED, Reason.NOT_SUBSCRIBED, pdu.gocb_ref, now))
            return
        ref = pdu.gocb_ref
        config = state.config
        if (pdu.simulation or header.simulation_bit) and not self.simulation_mode:
            add(events, WireEvent(Kind.REJECTED, Reason.SIMULATION, ref, now))
            return
        if pdu.dat_set != config.dat_set:
            add(events, WireEvent(Kind.REJECTED, Reason.DAT_SET_MISMATCH, ref, now, pdu.dat_set))
            return
        if pdu.conf_rev != config.conf_rev:
            add(events, WireEvent(Kind.REJECTED, Reason.CONF_REV_MISMATCH, ref, now,
                              str(pdu.conf_rev)))
            return
        if config.num_entries is not None and pdu.num_dat_set_entries != config.num_entries:
            add(events, WireEvent(Kind.REJECTED, Reason.ENTRIES_CONFIG_MISMATCH, ref, now,
                              str(pdu.num_dat_set_entries)))
            return
        t = pdu.t.timestamp()
        st, sq = pdu.st_num, pdu.sq_num
        last_st = state.st_num
        if last_st is None:
            reason = Reason.FIRST
        elif st == last_st:
            if t < state.t:
                add(events, WireEvent(Kind.REJECTED, Reason.REPLAY, ref, now,
                                  f"stNum {st} sqNum {sq} with older t"))
                return
            if 0 < _ahead(state.sq_num, sq) < _HALF_CYCLE:
                reason = Reason.RETRANSMISSION
            elif t > state.t:
                add(events, WireEvent(Kind.RESTART, Reason.SQNUM_RESET, ref, now,
                                  f"stNum {st} sqNum {state.sq_num} -> {sq} with newer t"))
                reason = Reason.NEW_STATE
            elif sq == state.sq_num:
                add(events, WireEvent(Kind.REJECTED, Reason.DUPLICATE, ref, now,
                                  f"stNum {st} sqNum {sq}"))
                return
            else:
                add(events, WireEvent(Kind.REJECTED, Reason.OUT_OF_ORDER, ref, now,
                                  f"sqNum {sq} after {state.sq_num}"))
                return
        elif _ahead(last_st, st) < _HALF_CYCLE:
            if t < state.t:
                add(events, WireEvent(Kind.REJECTED, Reason.STNUM_AHEAD_OLDER_T, ref, now,
                                  f"stNum {last_st} -> {st} with older t"))
                return
            if _ahead(last_st, st) > 1:
                add(events, WireEvent(Kind.MISSED_CHANGE, Reason.STNUM_GAP, ref, now,
                                  f"stNum {last_st} -> {st}"))
            reason = Reason.NEW_STATE
        elif t > state.t:
            add(events, WireEvent(Kind.RESTART, Reason.STNUM_RESET, ref, now,
                              f"stNum {last_st} -> {st}"))
            reason = Reason.NEW_STATE
        else:
            add(events, WireEvent(Kind.REJECTED, Reason.REPLAY, ref, now,
                              f"stNum {st} after {last_st} with no newer t"))
            return
        state.st_num, state.sq_num, state.t = st, sq, t
        state.deadline = now + pdu.time_allowed_to_live / 1000.0
        if state.stale:
            state.stale = False
            add(events, WireEvent(Kind.RECOVERED, Reason.FRAME_AFTER_STALE, ref, now))
        add(events, new_event((Kind.ACCEPTED, reason, ref, now, "", message)))
