"""Sampled Values subscriber (sans-I/O): demux by dst MAC, APPID and svID; supervises
smpCnt continuity (gaps, duplicates) and stream loss (no frame for `loss_periods` frame
periods, a frame carrying noASDU samples). After a loss the smpCnt reference is dropped:
the count may have wrapped any number of times, so the first sample back is no gap.
A stream whose config requires security accepts only frames with a valid IEC 62351-6 tag
(ied.security); the frame's tag is checked under the keys of its first ASDU's svID, valid
at the `utc` that `receive` is given."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from ied._accel import fast
from ied.ber import DecodeError
from ied.ethernet import SIMULATION_BIT, parse_header
from ied.security.keys import KeyStore
from ied.supervision import FrameSubscriber, Kind, Reason, WireEvent, new_event
from ied.sv.pdu import SvFrame, decode_frame_fast, decode_pdu
from ied.sv.stream import SV_ETHERTYPE, SvStreamConfig


@dataclass(slots=True)
class SvStreamState:
    """One subscribed stream's supervision state; sv_supervise and the relay's rest taker
    (ied/_fastgoose.c) read and write these fields by name."""

    config: SvStreamConfig
    loss_timeout: float
    smp_cnt: int | None = None
    deadline: float = float("inf")
    stale: bool = False    # lost: no sample for the loss timeout


class SvSubscriber(FrameSubscriber):
    STALE_REASON = Reason.STREAM_LOST
    by_address: dict[tuple[bytes, int], dict[str, SvStreamState]]

    def __init__(self, streams: Iterable[SvStreamConfig], *, loss_periods: int = 20,
                 min_loss_timeout: float = 0.0, simulation_mode: bool = False,
                 keys: KeyStore | None = None) -> None:
        super().__init__(keys)
        self.simulation_mode = simulation_mode
        for c in streams:
            timeout = max(loss_periods * max(1, c.no_asdu) / c.smp_rate, min_loss_timeout)
            self._register((c.dst_mac, c.appid), c.sv_id, SvStreamState(c, timeout))
            if c.security_required:
                self._require_authentication(c.sv_id)


    def _went_stale(self, state: SvStreamState) -> None:
        state.smp_cnt = None  # the next sample starts a new count: no bogus gap

    decode_fast = staticmethod(decode_frame_fast)

    def receive_l2(self, dst: bytes | None, src: bytes | None, rest: bytes, now: float,
                   events: list[WireEvent], utc: float | None = None) -> None:
        """Feed a frame split as (dst, src, rest-from-EtherType), e.g. from a cooked capture."""
        add = self._counter.add
        try:
            header = parse_header(dst, src, rest)
            if header.ethertype != SV_ETHERTYPE:
                add(events, WireEvent(Kind.REJECTED, Reason.NOT_SV, None, now))
                return
            if (dst or b"", header.appid) not in self.by_address:
                add(events, WireEvent(Kind.REJECTED, Reason.NOT_SUBSCRIBED, None, now))
                return
            asdus, security = decode_pdu(rest, header.apdu_start, header.apdu_stop)
        except DecodeError as exc:
            add(events, WireEvent(Kind.REJECTED, exc.reason, None, now, str(exc)))
            return
        state = self.by_address[(dst or b"", header.appid)].get(asdus[0].sv_id) if asdus else None
        if (state is not None and state.config.security_required
                and self._unauthentic(rest, header, asdus[0].sv_id, now, utc, events)):
            return
        self.supervise(SvFrame(header, asdus, security), now, events)

    def supervise(self, message: SvFrame, now: float, events: list[WireEvent]) -> None:
        """Demultiplex and supervise one decoded frame: in C where built (a frame per sample
        makes this a daemon's busiest code), else the reference below."""
        if fast is None or fast.sv_supervise(self.by_address, self.counts_by_key,
                                             self.simulation_mode, message, now,
                                             events) is None:
            self.supervise_reference(message, now, events)

    def supervise_reference(self, message: SvFrame, now: float, events: list[WireEvent]) -> None:
        """The decisions sv_supervise (ied/_fastgoose.c) must make alike."""
        add = self._counter.add
        header, asdus, _ = message
        group = self.by_address.get((header.dst or b"", header.appid))
        if group is None:
            add(events, WireEvent(Kind.REJECTED, Reason.NOT_SUBSCRIBED, None, now))
            return
        if header.reserved1 & SIMULATION_BIT and not self.simulation_mode:  # inline: hot path
            add(events, WireEvent(Kind.REJECTED, Reason.SIMULATION, None, now))
            return
        for asdu in asdus:
            s = group.get(asdu.sv_id)
            if s is None:
                add(events, WireEvent(Kind.REJECTED, Reason.NOT_SUBSCRIBED, asdu.sv_id, now))
                continue
            c = s.config
            if asdu.conf_rev != c.conf_rev:
                add(events, WireEvent(Kind.REJECTED, Reason.CONF_REV_MISMATCH, asdu.sv_id, now,
                                  str(asdu.conf_rev)))
                continue
            if s.smp_cnt is not None:
                rate = asdu.smp_rate or c.smp_rate  # the announced rate wins over SCL's
                expected = (s.smp_cnt + 1) % rate
                if asdu.smp_cnt == s.smp_cnt:
                    add(events, WireEvent(Kind.REJECTED, Reason.DUPLICATE, asdu.sv_id, now,
                                      f"smpCnt {asdu.smp_cnt}"))
                    continue
                if asdu.smp_cnt != expected:
                    missing = (asdu.smp_cnt - expected) % rate
                    add(events, WireEvent(Kind.GAP, Reason.SMPCNT_GAP, asdu.sv_id, now,
                                      f"{missing} samples missing before {asdu.smp_cnt}"))
            s.smp_cnt = asdu.smp_cnt
            s.deadline = now + s.loss_timeout
            if s.stale:
                s.stale = False
                add(events, WireEvent(Kind.RECOVERED, Reason.SAMPLE_AFTER_LOSS, asdu.sv_id, now))
            one = message if len(asdus) == 1 else SvFrame(header, (asdu,), None)
            add(events, new_event((Kind.ACCEPTED, Reason.SAMPLE, asdu.sv_id, now, "", one)))
