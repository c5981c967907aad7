"""What identifies and configures one Sampled Values stream (IEC 61850-9-2)."""

from __future__ import annotations

from dataclasses import dataclass

SV_ETHERTYPE = 0x88BA


@dataclass(frozen=True, slots=True)
class SvStreamConfig:
    dst_mac: bytes                    # 6 bytes, 01-0C-CD-04-00-00 .. 01-0C-CD-04-01-FF
    appid: int                        # 0x4000-0x7FFF
    sv_id: str
    dat_set: str | None = None
    conf_rev: int = 1
    smp_rate: int = 4800              # samples per second
    vlan_id: int | None = None
    vlan_priority: int = 4
    no_asdu: int = 1
    num_channels: int = 8             # quality+value pairs per ASDU
    security_required: bool = False   # a subscriber accepts only IEC 62351-6 signed frames
