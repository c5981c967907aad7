"""GOOSE publisher state machine (sans-I/O): stNum/sqNum, retransmission schedule, TAL.

On a data change stNum += 1, sqNum = 0 and the frame goes out at once; retransmissions follow
at MinTime, 2*MinTime, 4*MinTime ... up to the MaxTime heartbeat, sqNum += 1 each. Both
counters wrap to 1, never to 0 (IEC 61850-8-1). Every frame's timeAllowedtoLive is
`tal_factor` times the interval until the next frame, and never below `min_tal` (a
floor for receivers that are scheduled late, as processes on a busy host are). `t` is
the time of the last change.
The caller passes `now` (monotonic seconds, for the schedule) and `utc` (POSIX seconds, for
`t`) and sends the bytes it gets back. Given a key ring, every frame is signed (IEC 62351-6,
ied.security) with the ring's key current at `utc`, the clock key files and subscribers
use; `poll` then needs `utc` too (ValueError without it), a plain publisher does not.
"""

from __future__ import annotations

from typing import Any

from ied.data import Data, UtcTime
from ied.goose.pdu import GoosePdu, encode_fields_frame, utc_time
from ied.goose.stream import GooseStreamConfig
from ied.security.extension import sign_if_keyed
from ied.security.keys import KeyRing

COUNTER_MAX = 0xFFFFFFFF


def next_counter(value: int) -> int:
    return 1 if value >= COUNTER_MAX else value + 1


class GoosePublisher:
    def __init__(
        self,
        config: GooseStreamConfig,
        src_mac: bytes,
        *,
        simulation: bool = False,
        nds_com: bool = False,
        tal_factor: float = 2.0,
        min_tal: float = 0.0,
        keys: KeyRing | None = None,
    ) -> None:
        if config.min_time <= 0 or config.max_time < config.min_time:
            raise ValueError("need 0 < MinTime <= MaxTime")
        self.config = config
        self.src_mac = src_mac
        self.tal_factor = tal_factor
        self.min_tal = min_tal
        self.keys = keys
        # The state of the last frame; its GoosePdu is made only when asked.
        self._t = UtcTime(0, 0)
        self._st_num = 0  # 0: nothing sent yet
        self._sq_num = 0
        self._values: tuple[Data, ...] = ()
        self._tal = 0
        self._pdu: GoosePdu | None = None
        self._simulation = simulation
        self._nds_com = nds_com
        self._interval = config.min_time
        self._deadline = float("inf")

    @property
    def pdu(self) -> GoosePdu | None:
        """The last PDU sent, or None before the first change."""
        if self._pdu is None and self._st_num:
            self._pdu = GoosePdu(*self._fields())
        return self._pdu

    def next_deadline(self) -> float:
        return self._deadline

    def _tal_ms(self, interval: float) -> int:
        return max(1, round(max(self.tal_factor * interval, self.min_tal) * 1000))

    def _fields(self) -> tuple[Any, ...]:
        """GoosePdu's 13 field values, in its order, for the last state."""
        c = self.config
        return (c.gocb_ref, self._tal, c.dat_set, self._t, self._st_num, self._sq_num,
                c.conf_rev, self._values, c.go_id, self._simulation, self._nds_com, None, None)

    def _send(self, sq_num: int, interval: float, utc: float | None) -> bytes:
        """The frame of the current state, encoded straight from its fields (a GoosePdu per
        frame would cost more than the encoding: the publisher is on the trip path)."""
        c = self.config
        self._sq_num, self._tal, self._pdu = sq_num, self._tal_ms(interval), None
        frame = encode_fields_frame(self._fields(), c.dst_mac, self.src_mac, c.appid,
                                    c.vlan_id, c.vlan_priority)
        return sign_if_keyed(frame, self.keys, utc, c.gocb_ref)

    def change(self, values: tuple[Data, ...], now: float, utc: float) -> bytes:
        """A new state: the frame to send now. The first call starts at stNum 1."""
        c = self.config
        self._interval = c.min_time
        self._st_num = 1 if not self._st_num else next_counter(self._st_num)
        self._t, self._values = utc_time(utc), tuple(values)
        self._deadline = now + c.min_time
        return self._send(0, c.min_time, utc)

    def poll(self, now: float, utc: float | None = None) -> list[bytes]:
        """Retransmissions due by `now` (usually zero or one), signed at `utc` if keyed."""
        frames: list[bytes] = []
        while self._st_num and now >= self._deadline:
            self._interval = min(self._interval * 2, self.config.max_time)
            frames.append(self._send(next_counter(self._sq_num), self._interval, utc))
            # Anchored to the schedule; after a late poll, one frame and not a burst.
            self._deadline += self._interval
            if self._deadline <= now:
                self._deadline = now + self._interval
        return frames
