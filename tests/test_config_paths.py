"""Finding configuration: the flag, then the environment, then the checkout; never the
working directory; a one-line error naming what was searched when nothing answers."""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import pytest

from ied.config_paths import (
    CONFIGS,
    GRID_DESCRIPTION,
    MICROGRID_SCD,
    RELAY_SETTINGS,
    SCHEMA,
    DefaultFile,
    find_defaults,
)
from ied.errors import UsageError

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(autouse=True)
def _no_folder_variables(monkeypatch: pytest.MonkeyPatch) -> None:
    for folder in (CONFIGS, MICROGRID_SCD.folder, SCHEMA):
        monkeypatch.delenv(folder.variable, raising=False)


def test_without_the_environment_the_checkout_answers() -> None:
    assert GRID_DESCRIPTION.find() == REPO / "configs" / "microgrid.yaml"
    assert MICROGRID_SCD.find() == REPO / "scl" / "microgrid.scd"
    assert SCHEMA.search() == REPO / "ied" / "scl" / "schema" / "SCL2007B4"


def test_the_environment_comes_before_the_checkout(monkeypatch: pytest.MonkeyPatch,
                                                   tmp_path: Path) -> None:
    monkeypatch.setenv("IED_CONFIG_DIR", str(tmp_path))
    monkeypatch.setenv("IED_SCL_DIR", str(tmp_path))
    assert RELAY_SETTINGS.find() == tmp_path / "settings.yaml"  # an output need not exist
    assert MICROGRID_SCD.find() == tmp_path / "microgrid.scd"


def test_a_variable_naming_no_folder_is_an_error_not_a_fall_through(
        monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.setenv("IED_CONFIG_DIR", str(tmp_path / "gone"))
    with pytest.raises(UsageError, match=rf"IED_CONFIG_DIR={tmp_path / 'gone'}: is not a "
                                         "folder"):
        GRID_DESCRIPTION.find()


def test_nothing_found_names_every_place_searched(tmp_path: Path) -> None:
    nowhere = DefaultFile(replace(CONFIGS, in_checkout=tmp_path / "configs"), "microgrid.yaml")
    with pytest.raises(UsageError) as caught:
        nowhere.find(flag="--config")
    assert str(caught.value) == (
        f"microgrid.yaml: no configs folder: $IED_CONFIG_DIR is not set and {tmp_path}/configs "
        "is not a folder; give --config or set $IED_CONFIG_DIR")


def test_a_schema_folder_counts_only_with_its_scl_xsd(monkeypatch: pytest.MonkeyPatch,
                                                       tmp_path: Path) -> None:
    assert replace(SCHEMA, in_checkout=tmp_path).search() is None
    monkeypatch.setenv("IED_SCHEMA_DIR", str(tmp_path))
    with pytest.raises(UsageError, match=r"holds no SCL\.xsd"):
        SCHEMA.search()
    (tmp_path / "SCL.xsd").write_text("<schema/>")
    assert SCHEMA.search() == tmp_path


def test_find_defaults_keeps_what_the_operator_gave(monkeypatch: pytest.MonkeyPatch,
                                                    tmp_path: Path) -> None:
    monkeypatch.setenv("IED_CONFIG_DIR", str(tmp_path))
    parser = argparse.ArgumentParser()
    parser.add_argument("--settings", type=Path, default=RELAY_SETTINGS)
    parser.add_argument("--config", type=Path, default=GRID_DESCRIPTION)
    args = parser.parse_args(["--config", "mine.yaml"])
    assert args.settings is RELAY_SETTINGS  # argparse leaves a non-str default alone
    find_defaults(args)
    assert (args.settings, args.config) == (tmp_path / "settings.yaml", Path("mine.yaml"))


def _relay_from(cwd: Path, **env: str) -> subprocess.CompletedProcess[str]:
    """`ied relay` for R12 on the root namespace's eth0, which it refuses (exit 3) only
    after it has read its settings and grid description: no socket is ever opened."""
    environ = {k: v for k, v in os.environ.items() if not k.startswith("IED_")}
    environ["PYTHONPATH"] = str(REPO)
    return subprocess.run(
        [sys.executable, "-m", "ied", "relay", "--scl", str(REPO / "scl" / "microgrid.scd"),
         "--ied", "R12", "--iface", "eth0", "--status-socket", str(cwd / "R12.sock")],
        cwd=cwd, env={**environ, **env}, capture_output=True, text=True, timeout=60,
        check=False)


def test_a_command_started_elsewhere_reads_the_checkouts_configs(tmp_path: Path) -> None:
    done = _relay_from(tmp_path)
    assert done.returncode == 3 and "root network namespace" in done.stderr, done.stderr


def test_a_command_reads_the_folder_the_environment_names(tmp_path: Path) -> None:
    empty = tmp_path / "configs"
    empty.mkdir()
    done = _relay_from(tmp_path, IED_CONFIG_DIR=str(empty))
    assert done.returncode == 2, done.stderr
    assert done.stderr.strip() == (f"ied relay: {empty}/settings.yaml: no such settings file "
                                   "(run `ied settings derive`)")
    gone = _relay_from(tmp_path, IED_CONFIG_DIR=str(tmp_path / "gone"))
    assert gone.returncode == 2
    assert gone.stderr.strip() == f"ied relay: IED_CONFIG_DIR={tmp_path}/gone: is not a folder"
