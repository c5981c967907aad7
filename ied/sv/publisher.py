"""Sampled Values publisher (sans-I/O): numbers samples and builds frames.

smpCnt counts 0 .. smpRate-1 and wraps each second (9-2LE). The caller decides when a sample
is due (`next_deadline()` follows the nominal rate from `start`) and passes the channel values.

Every field of a 9-2 ASDU has a fixed size, so once a frame of a given shape (one ASDU, so
many channels) has been encoded, the next ones differ only in smpCnt and the sample: they
are made by patching a copy of that frame, which the encoder's own output defines.
Given a key ring, every frame is signed (IEC 62351-6, ied.security) after it is made, with
the ring's key current at the `utc` its last sample is given (the key file's clock; the
sample schedule is not UTC): a keyed publisher needs `utc` (ValueError without it).
"""

from __future__ import annotations

import struct
from typing import NamedTuple

from ied.security.extension import sign_if_keyed
from ied.security.keys import KeyRing
from ied.sv.pdu import SvAsdu, decode_frame, encode_frame
from ied.sv.stream import SvStreamConfig

QUALITY_GOOD = 0


class _Template(NamedTuple):
    channels: int
    frame: bytes
    smp_cnt_at: int
    sample_at: int
    layout: struct.Struct  # (value, quality) per channel
    values: struct.Struct  # value per channel; its pad bytes write quality 0 (good)


class SvPublisher:
    def __init__(self, config: SvStreamConfig, src_mac: bytes, *, start: float = 0.0,
                 smp_synch: int = 1, simulation: bool = False,
                 announce_rate: bool = False, first_sample: int = 0,
                 keys: KeyRing | None = None) -> None:
        """`announce_rate` sends the optional smpRate field (samples per second), so a
        subscriber learns the rate actually used when it differs from the SCL's.
        `first_sample` numbers the first sample (its smpCnt, before the wrap): a source
        whose first measurement is taken one period after its time 0 starts at 1, so that
        smpCnt / smpRate is the instant each sample was measured."""
        self.config = config
        self.announce_rate = announce_rate
        self.src_mac = src_mac
        self.smp_synch = smp_synch
        self.simulation = simulation
        self.keys = keys
        self._start = start - first_sample / config.smp_rate
        self._sent = first_sample
        self._pending: list[SvAsdu] = []
        self._template: _Template | None = None

    @property
    def smp_cnt(self) -> int:
        """The smpCnt the next sample will carry."""
        return self._sent % self.config.smp_rate

    def skip(self, samples: int) -> None:
        """Leave `samples` samples out: the next one carries a smpCnt that far ahead."""
        self._sent += samples

    def next_deadline(self) -> float:
        return self._start + self._sent / self.config.smp_rate

    def _patched(self, values: tuple[int, ...], qualities: tuple[int, ...] | None
                 ) -> bytes | None:
        """The next frame made by patching the template; None when no template fits.
        Without `qualities` every channel is good, and only the values are packed."""
        template = self._template
        if template is None or template.channels != len(values):
            return None
        out = bytearray(template.frame)
        struct.pack_into(">H", out, template.smp_cnt_at, self.smp_cnt)
        if qualities is None:
            template.values.pack_into(out, template.sample_at, *values)
        else:
            template.layout.pack_into(out, template.sample_at,
                                      *[x for pair in zip(values, qualities, strict=True)
                                        for x in pair])
        return bytes(out)

    def _learn(self, frame: bytes, channels: int) -> None:
        """Where smpCnt and the sample sit in a frame the encoder made (one ASDU, without
        refrTm): after svID [datSet] come smpCnt, confRev, smpSynch, [smpRate], sample."""
        asdu = decode_frame(frame).asdus[0]
        tail = (b"\x82\x02" + struct.pack(">H", asdu.smp_cnt) + b"\x83\x04"
                + struct.pack(">I", asdu.conf_rev) + b"\x85\x01" + bytes((asdu.smp_synch,)))
        if asdu.smp_rate is not None:
            tail += b"\x86\x02" + struct.pack(">H", asdu.smp_rate)
        at = frame.find(tail)
        sample_at = at + len(tail)
        if (at < 0 or 8 * channels >= 0x80
                or frame[sample_at : sample_at + 2] != bytes((0x87, 8 * channels))):
            return
        self._template = _Template(channels, bytes(frame), at + 2, sample_at + 2,
                                   struct.Struct(">" + "iI" * channels),
                                   struct.Struct(">" + "i4x" * channels))

    def sample(self, values: tuple[int, ...], qualities: tuple[int, ...] | None = None,
               utc: float | None = None) -> bytes | None:
        """Add one sample of every channel; returns a frame once noASDU samples are in."""
        c = self.config
        fast = self._patched(values, qualities or None) if c.no_asdu == 1 else None
        if fast is not None:
            self._sent += 1
            return sign_if_keyed(fast, self.keys, utc, c.sv_id)
        q = qualities or (QUALITY_GOOD,) * len(values)
        self._pending.append(SvAsdu(
            sv_id=c.sv_id, smp_cnt=self.smp_cnt, conf_rev=c.conf_rev, smp_synch=self.smp_synch,
            samples=tuple(zip(values, q, strict=True)), dat_set=c.dat_set,
            smp_rate=c.smp_rate if self.announce_rate else None,
        ))
        self._sent += 1
        if len(self._pending) < c.no_asdu:
            return None
        asdus, self._pending = tuple(self._pending), []
        frame = encode_frame(asdus, c.dst_mac, self.src_mac, c.appid, c.vlan_id,
                             c.vlan_priority, self.simulation)
        if c.no_asdu == 1 and self._template is None:
            self._learn(frame, len(values))
        return sign_if_keyed(frame, self.keys, utc, c.sv_id)
