"""A lossy network path as a pure model: seeded loss, duplication, reordering and delay.

This kernel has no sch_netem, so the lab impairs frames in a forwarder process
(ied.runtime.forwarder); what happens to each frame is decided here, without sockets or
clocks, so that a seed gives the same fate to the same frames and tests can check the rates.

A frame's fate is drawn from the seed and the message it carries, not from its place in the
stream: GOOSE by control block, sqNum and data (not stNum or t, which count and stamp the
publisher's life: a relay that started a little later has counted other health changes), SV
by svID and smpCnt, anything else by its bytes; the n-th frame of one message has its own
draw. So a run's fates do not depend on how many frames the host's timing let in before
(a heartbeat more or less), and the same scenario meets the same losses run after run.
The semantics follow netem's where it has them:
- loss first: a lost frame is neither duplicated nor delayed;
- a duplicated frame is two copies, each with its own delay and reordering draw;
- delay is `delay_ms` plus a uniform 0..`jitter_ms`, but jitter alone keeps the order (a
  copy never leaves before one offered earlier), so reordering is only what `reorder` asks;
- a copy picked for reordering skips the queue and leaves at once, ahead of every copy still
  delayed (netem's `reorder`). With nothing queued it overtakes nothing and is not counted.
"""

from __future__ import annotations

import heapq
import random
from collections import Counter
from dataclasses import asdict, dataclass, field, fields
from typing import Any

from ied.ber import DecodeError
from ied.ethernet import frame_ethertype
from ied.goose import pdu as goose_pdu
from ied.goose.stream import GOOSE_ETHERTYPE
from ied.sv import pdu as sv_pdu
from ied.sv.stream import SV_ETHERTYPE

DIRECTIONS = ("both", "to-host", "from-host")
_RATES = ("loss", "duplicate", "reorder")
REMEMBERED = 100_000  # messages whose frames the model counts; then it starts again (memory)


@dataclass(frozen=True, slots=True)
class ImpairmentSpec:
    """What one port does to frames: rates are shares of frames (0..1), times milliseconds.
    `direction` and `sv` say which frames meet the model: towards the host, from it or both;
    GOOSE only, or Sampled Values too."""

    loss: float = 0.0
    duplicate: float = 0.0
    reorder: float = 0.0
    delay_ms: float = 0.0
    jitter_ms: float = 0.0
    direction: str = "both"
    sv: bool = False

    def __post_init__(self) -> None:
        for name in _RATES:
            if not 0.0 <= getattr(self, name) <= 1.0:
                raise ValueError(f"{name}={getattr(self, name)}: a share from 0 to 1 (or 0-100%)")
        if self.delay_ms < 0 or self.jitter_ms < 0:
            raise ValueError("delay_ms and jitter_ms cannot be negative")
        if self.direction not in DIRECTIONS:
            raise ValueError(f"direction={self.direction}: one of {', '.join(DIRECTIONS)}")

    def text(self) -> str:
        """The spec as parse_spec reads it back, defaults left out."""
        default = ImpairmentSpec()
        return ",".join(f"{f.name}={_value_text(getattr(self, f.name))}" for f in fields(self)
                        if getattr(self, f.name) != getattr(default, f.name)) or "none"


def _value_text(value: object) -> str:
    if isinstance(value, bool):
        return "1" if value else "0"
    return f"{value:g}" if isinstance(value, float) else str(value)


def parse_spec(text: str) -> ImpairmentSpec:
    """`loss=20%,duplicate=5%,reorder=25%,jitter_ms=5`: rates as shares or percentages,
    `sv=1` to impair Sampled Values too, `direction=to-host|from-host|both`."""
    keys = [f.name for f in fields(ImpairmentSpec)]
    values: dict[str, Any] = {}
    for item in filter(None, (part.strip() for part in text.split(","))):
        key, sep, raw = item.partition("=")
        key = key.strip()
        if not sep or key not in keys:
            raise ValueError(f"{item!r}: use key=value with a key of {', '.join(keys)}")
        raw = raw.strip()
        try:
            if key == "direction":
                values[key] = raw
            elif key == "sv":
                values[key] = {"1": True, "0": False, "yes": True, "no": False}[raw.lower()]
            elif raw.endswith("%"):
                values[key] = float(raw[:-1]) / 100
            else:
                values[key] = float(raw)
        except (KeyError, ValueError):
            raise ValueError(f"{item!r}: not a value for {key}") from None
    return ImpairmentSpec(**values)


def message_key(frame: bytes) -> str:
    """What makes two frames the same message to the model, whatever their timing: the
    fields a publisher's schedule and the scenario decide, not those its clock does."""
    ethertype = frame_ethertype(frame)
    try:
        if ethertype == GOOSE_ETHERTYPE:
            pdu = goose_pdu.decode_frame(frame).pdu
            return f"goose {pdu.gocb_ref} {pdu.sq_num} {pdu.all_data!r}"
        if ethertype == SV_ETHERTYPE:
            asdus = sv_pdu.decode_frame(frame).asdus
            return "sv " + " ".join(f"{a.sv_id} {a.smp_cnt}" for a in asdus)
    except DecodeError:
        pass
    return frame.hex()


@dataclass(slots=True)
class ImpairmentCounters:
    """What the model did to the frames it was offered (copies: frames plus duplicates)."""

    offered: int = 0
    lost: int = 0
    duplicated: int = 0
    reordered: int = 0        # copies that left ahead of at least one frame offered before
    delayed: int = 0          # copies that left later than offered
    delay_ms_total: float = 0.0
    delay_ms_max: float = 0.0

    def as_dict(self) -> dict[str, float]:
        return asdict(self)


@dataclass(order=True, slots=True)
class _Queued:
    at: float
    seq: int
    offered: float = field(compare=False)
    frame: bytes = field(compare=False)


class Impairment:
    """One direction of one port. offer() each frame with the time it arrived; due(now)
    returns the copies whose time has come, in the order they leave; next_deadline() is
    when the next one leaves (a timer owner of ied.runtime.loop)."""

    def __init__(self, spec: ImpairmentSpec, seed: int | str) -> None:
        self.spec = spec
        self.counters = ImpairmentCounters()
        self._seed = seed
        self._seen: Counter[str] = Counter()  # message -> frames of it offered so far
        self._queue: list[_Queued] = []
        self._seq = 0
        self._tail = float("-inf")  # when the last in-order copy leaves

    def offer(self, frame: bytes, now: float) -> None:
        key = message_key(frame)
        if len(self._seen) >= REMEMBERED:
            self._seen.clear()
        fate = random.Random(f"{self._seed}/{key}/{self._seen[key]}")
        self._seen[key] += 1
        spec, draw, counters = self.spec, fate.random, self.counters
        counters.offered += 1
        if draw() < spec.loss:
            counters.lost += 1
            return
        copies = 1
        if draw() < spec.duplicate:
            counters.duplicated += 1
            copies = 2
        for _ in range(copies):
            if draw() < spec.reorder:
                at = now
                if self._tail > now:
                    counters.reordered += 1
            else:
                delay = spec.delay_ms + fate.uniform(0.0, spec.jitter_ms)
                at = max(now + delay / 1000.0, self._tail)
                self._tail = at
            self._seq += 1
            heapq.heappush(self._queue, _Queued(at, self._seq, now, frame))

    def next_deadline(self) -> float:
        return self._queue[0].at if self._queue else float("inf")

    def due(self, now: float) -> list[bytes]:
        out = []
        queue, counters = self._queue, self.counters
        while queue and queue[0].at <= now:
            item = heapq.heappop(queue)
            waited_ms = (item.at - item.offered) * 1000.0
            if waited_ms > 0:
                counters.delayed += 1
                counters.delay_ms_total += waited_ms
                counters.delay_ms_max = max(counters.delay_ms_max, waited_ms)
            out.append(item.frame)
        return out
