"""The shipped SCD, grid description and settings as the in-memory fleet takes them, for the
tests that run it: its own (test_memory.py), and those that take its decisions as the
unimpaired reference of a live run (test_impaired.py)."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from ied.fleet.memory import MemoryFleet
from ied.grid.scenario import load_scenario
from ied.grid.topology import Grid, load_grid
from ied.protection.groups import SettingGroups
from ied.protection.settings import ProtectionSettings
from ied.scl.loader import load
from ied.scl.model import SclDocument
from ied.security.keys import KeyStore

REPO = Path(__file__).resolve().parents[2]
CONFIG = REPO / "configs" / "microgrid.yaml"
Logs = dict[str, list[dict[str, object]]]


@pytest.fixture(scope="module")
def scd() -> SclDocument:
    return load(REPO / "scl" / "microgrid.scd")


@pytest.fixture(scope="module")
def grid() -> Grid:
    return load_grid(CONFIG)


@pytest.fixture(scope="module")
def groups() -> dict[str, SettingGroups]:
    """The shipped setting groups of every relay, as `ied relay --settings` reads them."""
    text = (REPO / "configs" / "settings.yaml").read_text()
    relays = yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))["relays"]
    return {name: SettingGroups.from_dict(spec) for name, spec in relays.items()}


def fleet(scd: SclDocument, grid: Grid, groups: dict[str, SettingGroups], scenario: Path,
          relays: tuple[str, ...] | list[str], keys: KeyStore | None = None) -> MemoryFleet:
    protection = ProtectionSettings.from_mapping(yaml.safe_load(CONFIG.read_text())["protection"])
    return MemoryFleet(scd, relays, groups, protection, grid, load_scenario(scenario, grid),
                       keys=keys)


def run(scd: SclDocument, grid: Grid, groups: dict[str, SettingGroups], scenario: Path,
        relays: tuple[str, ...] | list[str]) -> Logs:
    return fleet(scd, grid, groups, scenario, relays).run()
