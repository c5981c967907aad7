"""Events and counters shared by the GOOSE and SV subscribers.

Every frame a subscriber looks at ends as one event: accepted, or rejected with a reason;
supervision adds events of its own (stale, restart, missed change, recovered). Each event is
counted by `kind:reason`, so nothing is dropped silently.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import partial
from operator import attrgetter
from typing import Any, NamedTuple, Protocol

from ied.ethernet import Header, no_fast_path
from ied.security.keys import KeyRing, KeyStore

# Supervision floors for IEDs that are processes on a shared host, where a few milliseconds
# of scheduling delay are normal: a status GOOSE lives at least MIN_TAL, and a merging unit
# is lost only after SV_LOSS_TIMEOUT without a sample (an emulated fleet measures both on
# its fleet clock, ied.runtime.pacing).
MIN_TAL = 0.050
SV_LOSS_TIMEOUT = 0.050


class Kind:
    """What an event is (WireEvent.kind). Spelled only here: the C supervision is handed these
    very strings (ied._accel)."""

    ACCEPTED = "accepted"
    REJECTED = "rejected"
    STALE = "stale"                  # no frame before the stream's deadline
    RECOVERED = "recovered"          # a frame again after stale
    RESTART = "restart"              # the publisher started its counters again
    MISSED_CHANGE = "missed-change"  # GOOSE: stNum skipped
    GAP = "gap"                      # SV: smpCnt skipped


class Reason:
    """Why (WireEvent.reason), for what supervision decides; a rejection by the codec carries
    its DecodeError's reason instead. Spelled only here, as Kind."""

    FIRST = "first"                  # accepted: the first frame of a stream
    NEW_STATE = "new-state"
    RETRANSMISSION = "retransmission"
    SAMPLE = "sample"                # accepted: an SV sample
    NOT_SUBSCRIBED = "not-subscribed"
    NOT_GOOSE = "not-goose"
    NOT_SV = "not-sv"
    TRUNCATED = "truncated"          # shorter than an Ethernet header
    SIMULATION = "simulation"        # a simulation frame to a subscriber not in simulation
    DAT_SET_MISMATCH = "dat-set-mismatch"
    CONF_REV_MISMATCH = "conf-rev-mismatch"
    ENTRIES_CONFIG_MISMATCH = "entries-config-mismatch"
    REPLAY = "replay"
    # a replay too: a publisher's t is the time of its last change and only moves forward
    STNUM_AHEAD_OLDER_T = "stnum-ahead-older-t"
    DUPLICATE = "duplicate"
    OUT_OF_ORDER = "out-of-order"
    SQNUM_RESET = "sqnum-reset"
    STNUM_RESET = "stnum-reset"
    STNUM_GAP = "stnum-gap"
    SMPCNT_GAP = "smpcnt-gap"
    FRAME_AFTER_STALE = "frame-after-stale"
    SAMPLE_AFTER_LOSS = "sample-after-loss"
    DEADLINE = "deadline"            # stale: the generic deadline passed
    TAL_EXPIRED = "tal-expired"      # stale: GOOSE timeAllowedToLive
    STREAM_LOST = "stream-lost"      # stale: no SV sample for the loss timeout
    # rejected by IEC 62351-6 authentication, on a stream whose config requires it
    AUTH_MISSING = "auth-missing"            # no security extension (Reserved1 length 0)
    AUTH_TRUNCATED = "auth-truncated"        # extension or tag shorter than announced
    AUTH_MALFORMED = "auth-malformed"        # extension not of our layout (docs/security.md)
    AUTH_WRONG_ALGORITHM = "auth-wrong-algorithm"  # not the stream's configured MAC
    AUTH_UNKNOWN_KEY = "auth-unknown-key"    # key id not in the stream's key ring
    AUTH_KEY_EXPIRED = "auth-key-expired"    # a known key, not valid at this time
    AUTH_BAD_MAC = "auth-bad-mac"            # forged or tampered: the tag does not match


class WireEvent(NamedTuple):
    kind: str        # a Kind
    reason: str      # a Reason, or a DecodeError's reason for a frame the codec rejects
    stream: str | None  # gocbRef or svID; None when the frame could not be attributed
    time: float      # monotonic time the event was decided at
    detail: str = ""
    message: object = None  # the decoded frame for accepted events


# WireEvent((kind, reason, stream, time, detail, message)) without the Python-level __new__ of a
# NamedTuple: one per accepted frame, and that frame is often the first work of a process
# woken from idle, where every Python frame costs microseconds.
new_event: Callable[[tuple[str, str, str | None, float, str, object]], WireEvent] = partial(
    tuple.__new__, WireEvent)


class EventCounter:
    """Counts by (kind, reason) in `by_key` (the C fast path counts there too); `counts`
    names them kind:reason."""

    def __init__(self) -> None:
        self.by_key: dict[tuple[str, str], int] = {}

    def add(self, events: list[WireEvent], event: WireEvent) -> None:
        key = event[:2]
        self.by_key[key] = self.by_key.get(key, 0) + 1
        events.append(event)

    @property
    def counts(self) -> dict[str, int]:
        return {f"{kind}:{reason}": n for (kind, reason), n in self.by_key.items()}


class SupervisedStream(Protocol):
    """A subscribed stream's state. The C supervision reads and writes its fields by name."""

    deadline: float   # when the stream goes stale without another frame; inf once stale
    stale: bool


class FrameSubscriber:
    """What the GOOSE and SV subscribers share: counting; cutting a whole Ethernet frame into
    (dst, src, rest) for their `receive_l2`, which also takes captures without a destination
    (Linux cooked); and the timer that declares a stream stale when its deadline passes
    (TAL for GOOSE, stream loss for SV), whatever the next frame does.

    What the C supervision is handed, per frame, is public: `by_address`, the stream states
    by (dst, APPID) by stream name, which it reads and updates, and `counts_by_key`, the
    counts by (kind, reason), which it adds to."""

    STALE_REASON = Reason.DEADLINE
    by_address: dict[tuple[bytes, int], dict[str, SupervisedStream]]

    def __init__(self, keys: KeyStore | None = None) -> None:
        self.keys = keys  # IEC 62351-6 keys of the streams that require a tag
        self._counter = EventCounter()
        self.by_address = {}
        self.counts_by_key = self._counter.by_key
        self._deadlines = attrgetter("deadline")
        self._states: list[SupervisedStream] = []
        # stream -> authenticate(rest, header, utc=...) under its ring, for those needing a tag
        self._tag_checks: dict[str, partial[str | None]] = {}

    def _register(self, address: tuple[bytes, int], name: str, state: SupervisedStream) -> None:
        group = self.by_address.setdefault(address, {})
        if name in group:  # configured again: the new state replaces the old one
            self._states.remove(group[name])
        group[name] = state
        self._states.append(state)

    def _require_authentication(self, stream: str) -> None:
        """Send every frame the reference way, where its bytes are at hand to check: the C
        whole-frame decoder does not look past Length, where the security extension is.
        `stream`'s tag check is bound to its key ring here, once, not per frame."""
        from ied.security.extension import authenticate  # it imports Reason from here

        self.decode_fast = no_fast_path  # type: ignore[method-assign]
        self._tag_checks[stream] = partial(authenticate, ring=self.key_ring(stream))

    def key_ring(self, stream: str) -> KeyRing:
        """The keys a tag on `stream` is checked under (none without a key file)."""
        return (self.keys or KeyStore()).ring(stream)

    def _unauthentic(self, rest: bytes, header: Header, stream: str, now: float,
                     utc: float | None, events: list[WireEvent]) -> bool:
        """Count and report a frame of `stream` without a valid IEC 62351-6 tag, its key's
        validity judged at `utc` (the key file's clock). ValueError without `utc`: a tag is
        never checked on another clock."""
        if utc is None:
            raise ValueError(f"{stream} requires a tag: receive it with utc (POSIX seconds)")
        reason = self._tag_checks[stream](rest, header, utc=utc)
        if reason is None:
            return False
        self._counter.add(events, WireEvent(Kind.REJECTED, reason, stream, now))
        return True

    def next_deadline(self) -> float:
        """The earliest stream deadline (a stale or unheard stream's is infinite). The event
        loop asks before every sleep, so this is one C-level pass."""
        return min(map(self._deadlines, self._states), default=float("inf"))

    def poll(self, now: float) -> list[WireEvent]:
        events: list[WireEvent] = []
        for group in self.by_address.values():
            for name, state in group.items():
                if not state.stale and now >= state.deadline:
                    state.stale, state.deadline = True, float("inf")
                    self._went_stale(state)
                    self._counter.add(events, WireEvent(Kind.STALE, self.STALE_REASON, name, now))
        return events

    def _went_stale(self, state: Any) -> None:
        """What a stream forgets when it goes stale (nothing by default)."""

    @property
    def counts(self) -> dict[str, int]:
        return self._counter.counts

    @staticmethod
    def decode_fast(frame: bytes) -> Any:
        """The codec's C decoder for a whole frame, or None: not built, or declined."""
        return None

    def receive_l2(self, dst: bytes | None, src: bytes | None, rest: bytes, now: float,
                   events: list[WireEvent], utc: float | None = None) -> None:
        """Decode with the reference codec, which names every rejection, then supervise;
        `utc` as `receive` takes it."""
        raise NotImplementedError

    def supervise(self, message: Any, now: float, events: list[WireEvent]) -> None:
        """Demultiplex and supervise one decoded frame."""
        raise NotImplementedError

    def receive(self, frame: bytes, now: float, utc: float | None = None) -> list[WireEvent]:
        """Feed one Ethernet frame; get the events it causes. A well-formed frame is decoded
        in one C call; anything the fast path declines goes the reference way. `now` runs
        the supervision; `utc` (POSIX seconds) judges the keys of a stream that requires a
        tag, and only such a stream needs it (ValueError when it comes without)."""
        events: list[WireEvent] = []
        decoded = self.decode_fast(frame)
        if decoded is not None:
            self.supervise(decoded, now, events)
        else:
            self.receive_undecoded(frame, now, utc, events)
        return events

    def receive_undecoded(self, frame: bytes, now: float, utc: float | None,
                          events: list[WireEvent]) -> None:
        """A frame the C decoder declined (or none built): too short, or the reference way."""
        if len(frame) < 14:
            self._counter.add(events, WireEvent(Kind.REJECTED, Reason.TRUNCATED, None, now))
        else:
            self.receive_l2(frame[0:6], frame[6:12], frame[12:], now, events, utc)
