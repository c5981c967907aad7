"""What identifies and configures one GOOSE stream: the contract between SCL, publisher and
subscriber. SCL resolution produces these; the publisher sends by them; the subscriber
accepts by them. Times are in seconds."""

from __future__ import annotations

from dataclasses import dataclass

GOOSE_ETHERTYPE = 0x88B8


@dataclass(frozen=True, slots=True)
class GooseStreamConfig:
    dst_mac: bytes                    # 6 bytes, 01-0C-CD-01-00-00 .. 01-0C-CD-01-01-FF
    appid: int                        # 0x0000-0x3FFF
    gocb_ref: str                     # e.g. "R12PROT/LLN0$GO$gcbStatus"
    dat_set: str                      # e.g. "R12PROT/LLN0$dsStatus"
    conf_rev: int = 1
    go_id: str | None = None
    vlan_id: int | None = None        # None: untagged; 0: priority tagged
    vlan_priority: int = 4
    min_time: float = 0.002           # first retransmission interval
    max_time: float = 1.0             # heartbeat interval
    num_entries: int | None = None    # numDatSetEntries expected by a subscriber
    member_types: tuple[str, ...] = ()  # Data type names of allData members, if known
    security_required: bool = False   # a subscriber accepts only IEC 62351-6 signed frames
