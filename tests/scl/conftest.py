"""Shared fixtures for the SCL tests: third-party data (skipped when missing), the microgrid
description and its generated SCD, and a runner for the `ied scl` command line."""

from __future__ import annotations

import contextlib
import io
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml

import ied.cli
from ied.scl.generate import generate, group_settings_from
from ied.scl.model import SclDocument

REPO = Path(__file__).resolve().parents[2]
INTEROP = REPO / ".." / "shared" / "interop-data"
SCL_DIR = INTEROP / "scl"
XSD_DIR = INTEROP / "xsd" / "SCL2007B4"
MICROGRID_YAML = REPO / "configs" / "microgrid.yaml"
MICROGRID_SCD = REPO / "scl" / "microgrid.scd"


def interop_files() -> list[Path]:
    return sorted(SCL_DIR.glob("*")) if SCL_DIR.is_dir() else []


@pytest.fixture
def scl_dir() -> Path:
    if not SCL_DIR.is_dir():
        pytest.skip(f"third-party SCL files not found at {SCL_DIR}")
    return SCL_DIR


@pytest.fixture
def xsd_dir() -> Path:
    if not (XSD_DIR / "SCL.xsd").is_file():
        pytest.skip(f"IEC 61850-6 schema not found at {XSD_DIR}")
    return XSD_DIR


@pytest.fixture(scope="session")
def microgrid_config() -> dict[str, Any]:
    return yaml.safe_load(MICROGRID_YAML.read_text())


@pytest.fixture(scope="session")
def microgrid(microgrid_config: dict[str, Any]) -> SclDocument:
    """The SCD as committed: the grid description plus the derived setting groups."""
    settings = REPO / "configs" / "settings.yaml"
    groups = group_settings_from(yaml.safe_load(settings.read_text())) if settings.exists() \
        else None
    return generate(microgrid_config, groups)


class CliResult:
    def __init__(self, code: int, out: str, err: str) -> None:
        self.code, self.out, self.err = code, out, err


@pytest.fixture
def run_cli(monkeypatch: pytest.MonkeyPatch) -> Callable[..., CliResult]:
    """`ied scl ...` through the real dispatcher, with this package registered."""
    monkeypatch.setattr(ied.cli, "COMMAND_MODULES", ("ied.commands.scl",))

    def run(*argv: str | Path) -> CliResult:
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = ied.cli.main(["scl", *map(str, argv)])
        return CliResult(code, out.getvalue(), err.getvalue())
    return run


@pytest.fixture(scope="session")
def microgrid_xml(microgrid: SclDocument) -> bytes:
    from ied.scl.writer import to_xml
    return to_xml(microgrid)


class Grid:
    """An independent reading of the grid description, as the tests' oracle."""

    def __init__(self, config: dict[str, Any]) -> None:
        self.number = {bus: int(bus.lstrip("B")) for bus in config["buses"]}
        self.lines = [(name, spec["from"], spec["to"]) for name, spec in config["lines"].items()]
        self.relays: list[tuple[str, str, str, str]] = []  # name, line, here, there
        for name, a, b in self.lines:
            self.relays.append((f"R{self.number[a]}{self.number[b]}", name, a, b))
            self.relays.append((f"R{self.number[b]}{self.number[a]}", name, b, a))
        self.sources = list(config["sources"])

    def at(self, bus: str) -> list[str]:
        return [r for r, _, here, _ in self.relays if here == bus]

    def roles(self, relay: str) -> dict[str, set[str]]:
        _, line, here, there = next(r for r in self.relays if r[0] == relay)
        n = self.number
        others = [(a, b) for name, a, b in self.lines if name != line and there in (a, b)]
        far = [b if a == there else a for a, b in others]
        return {"opposite_adjacent": {f"R{n[there]}{n[here]}"},
                "downstream_same": {f"R{n[there]}{n[k]}" for k in far},
                "downstream_opposite": {f"R{n[k]}{n[there]}" for k in far}}


@pytest.fixture(scope="session")
def grid(microgrid_config: dict[str, Any]) -> Grid:
    return Grid(microgrid_config)
