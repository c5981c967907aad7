"""`ied settings derive` reproduces the committed settings and SCD byte for byte."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from ied.protection.groups import AMPS_STEP, SettingGroups

REPO = Path(__file__).resolve().parents[2]
SETTINGS = REPO / "configs" / "settings.yaml"
SCD = REPO / "scl" / "microgrid.scd"


@pytest.fixture(scope="module")
def derived(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path, str]:
    """R12 and R21 derived afresh over a copy of the committed settings (the others are
    merged from it as they stand), as `ied settings derive --relays` does."""
    out = tmp_path_factory.mktemp("derive")
    settings, scd = out / "settings.yaml", out / "microgrid.scd"
    shutil.copyfile(SETTINGS, settings)
    run = subprocess.run(
        [sys.executable, "-m", "ied", "settings", "derive", "--relays", "R12,R21",
         "--settings-out", str(settings), "--scl-out", str(scd)],
        cwd=REPO, capture_output=True, text=True, timeout=600, check=False)
    assert run.returncode == 0, run.stderr
    return settings, scd, run.stdout + run.stderr


def test_a_fresh_derivation_equals_the_committed_files(derived: tuple[Path, Path, str]) -> None:
    settings, scd, _ = derived
    assert settings.read_bytes() == SETTINGS.read_bytes(), \
        "configs/settings.yaml is stale: run `ied settings derive`"
    assert scd.read_bytes() == SCD.read_bytes(), "scl/microgrid.scd is stale"


def test_settings_are_in_setting_steps_and_keep_above_their_floors() -> None:
    relays = yaml.safe_load(SETTINGS.read_text())["relays"]
    for name, data in relays.items():
        groups = SettingGroups.from_dict(data)  # checks every pickup against its floors
        for g in groups.groups:
            for amps in (g.pickup_a, g.lower_a, g.upper_a):
                assert abs(amps / AMPS_STEP - round(amps / AMPS_STEP)) < 1e-6, (name, amps)
            assert abs(g.time_multiplier / 0.005 - round(g.time_multiplier / 0.005)) < 1e-6


def test_derive_names_the_conditions_a_relay_is_blind_in(derived: tuple[Path, Path, str]) -> None:
    *_, output = derived
    assert "R12 cannot tell its zone's fault from load in" in output
