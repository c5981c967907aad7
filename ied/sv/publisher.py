"""Sampled Values publisher (sans-I/O): numbers samples and builds frames.

smpCnt counts 0 .. smpRate-1 and wraps each second (9-2LE). The caller decides when a sample
is due (`next_deadline()` follows the nominal rate from `start`) and passes the channel values.
"""

from __future__ import annotations

from ied.sv.pdu import SvAsdu, encode_frame
from ied.sv.stream import SvStreamConfig

QUALITY_GOOD = 0


class SvPublisher:
    def __init__(self, config: SvStreamConfig, src_mac: bytes, *, start: float = 0.0,
                 smp_synch: int = 1, simulation: bool = False) -> None:
        self.config = config
        self.src_mac = src_mac
        self.smp_synch = smp_synch
        self.simulation = simulation
        self._start = start
        self._sent = 0
        self._pending: list[SvAsdu] = []

    @property
    def smp_cnt(self) -> int:
        """The smpCnt the next sample will carry."""
        return self._sent % self.config.smp_rate

    def next_deadline(self) -> float:
        return self._start + self._sent / self.config.smp_rate

    def sample(self, values: tuple[int, ...], qualities: tuple[int, ...] | None = None
               ) -> bytes | None:
        """Add one sample of every channel; returns a frame once noASDU samples are in."""
        c = self.config
        q = qualities or (QUALITY_GOOD,) * len(values)
        self._pending.append(SvAsdu(
            sv_id=c.sv_id, smp_cnt=self.smp_cnt, conf_rev=c.conf_rev, smp_synch=self.smp_synch,
            samples=tuple(zip(values, q, strict=True)), dat_set=c.dat_set,
        ))
        self._sent += 1
        if len(self._pending) < c.no_asdu:
            return None
        asdus, self._pending = tuple(self._pending), []
        return encode_frame(asdus, c.dst_mac, self.src_mac, c.appid, c.vlan_id,
                            c.vlan_priority, self.simulation)
