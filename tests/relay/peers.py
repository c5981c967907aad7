"""Shared pieces for relay tests: the generated SCD, R12's Table III groups, and a way to
build the frames R12's peers would send, all from the project's own configuration."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from ied.data import Data
from ied.goose.publisher import GoosePublisher
from ied.protection.groups import SettingGroups, derive_setting_groups, min_fault_table
from ied.protection.settings import ProtectionSettings
from ied.relay.node import status_data
from ied.relay.wiring import RelayWiring, relay_wiring
from ied.scl.resolve import resolve_ied
from ied.sv.publisher import SvPublisher

REPO = Path(__file__).resolve().parents[2]
SCD = REPO / "scl" / "microgrid.scd"


def _yaml(name: str) -> dict[str, Any]:
    return yaml.safe_load((REPO / "configs" / name).read_text())


PROTECTION = ProtectionSettings.from_mapping(_yaml("microgrid.yaml")["protection"])


def wiring_of(scd: Any, name: str) -> RelayWiring:
    return relay_wiring(resolve_ied(scd, name))


def r12_groups() -> SettingGroups:
    return derive_setting_groups(
        "R12", min_fault_table(_yaml("paper_tables.yaml")["R12_min_fault_current_a"]),
        tolerance=PROTECTION.setting_group_tolerance, margin=PROTECTION.pickup_margin,
        curve=PROTECTION.default_curve, time_multiplier=PROTECTION.time_multiplier)


def status(picked_up: bool, tripped: bool = False) -> tuple[Data, ...]:
    """A neighbour's status data set, in dsStatus order."""
    return status_data((picked_up, 1 if picked_up else 0, tripped, 1, 1))


UTC = 1.7e9  # when the merging unit's samples are signed (a keyed stream's keys' clock)


class Peers:
    """Publishers standing in for R12's neighbours and its bus's merging unit."""

    def __init__(self, scd: Any, wiring: RelayWiring) -> None:
        self.goose = {n.name: GoosePublisher(wiring_of(scd, n.name).status, bytes(6))
                      for n in wiring.neighbours}
        self.mu = SvPublisher(wiring.measurement.stream, bytes(6))
        self.channels = wiring.measurement.stream.num_channels
        self.channel = wiring.measurement.channel

    def neighbour(self, name: str, picked_up: bool, now: float) -> bytes:
        return self.goose[name].change(status(picked_up), now, 1.7e9 + now)

    def current(self, amps: float) -> bytes:
        values = [0] * self.channels
        values[self.channel] = round(amps * 1000)
        frame = self.mu.sample(tuple(values), utc=UTC)
        assert frame is not None
        return frame
