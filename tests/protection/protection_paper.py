"""The paper's tables and the project's protection settings, read from configs/, so the
tests check the code against the transcribed paper rather than against itself."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from ied.protection.groups import (
    GridCondition,
    SettingGroups,
    derive_setting_groups,
    min_fault_table,
)
from ied.protection.roles import NeighbourRoles
from ied.protection.settings import ProtectionSettings

REPO = Path(__file__).resolve().parents[2]


def _load(name: str) -> dict[str, Any]:
    with (REPO / "configs" / name).open(encoding="utf-8") as f:
        return yaml.safe_load(f)


PAPER: dict[str, Any] = _load("paper_tables.yaml")
MICROGRID: dict[str, Any] = _load("microgrid.yaml")
SETTINGS = ProtectionSettings.from_mapping(MICROGRID["protection"])
R12_TABLE: dict[GridCondition, float] = min_fault_table(PAPER["R12_min_fault_current_a"])
_NEIGHBOURS = PAPER["relay_rules"]["R12_neighbours"]
R12_ROLES = NeighbourRoles(
    _NEIGHBOURS["opposite_adjacent"],
    tuple(_NEIGHBOURS["downstream_same_direction"]),
    tuple(_NEIGHBOURS["downstream_opposite_direction"]),
)


def r12_groups() -> SettingGroups:
    """R12's groups derived with the project's settings."""
    return derive_setting_groups(
        "R12",
        R12_TABLE,
        tolerance=SETTINGS.setting_group_tolerance,
        margin=SETTINGS.pickup_margin,
        curve=SETTINGS.default_curve,
        time_multiplier=SETTINGS.time_multiplier,
    )
