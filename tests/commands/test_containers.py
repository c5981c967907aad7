"""`ied containers` refuses what it cannot honour before it touches the host, with the exit
codes of every command: 2 for compose arguments, 3 for a host that cannot run the recipe.
The recipe itself runs in tests/fleet/test_containers.py."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from ied import cli
from ied.commands.containers import compose_arguments
from ied.errors import EXIT_BAD_INPUT, EXIT_LINK_ERROR

REPO = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("args", [["up", "--detach"], ["--", "up", "-d"], ["up", "--build"],
                                  ["build"]])
def test_runner_refuses_what_it_cannot_do(args: list[str]) -> None:
    done = subprocess.run([sys.executable, "-m", "ied", "containers", *args], cwd=REPO,
                          capture_output=True, text=True, check=False)
    assert done.returncode == EXIT_BAD_INPUT
    assert done.stderr.startswith("ied containers: ") and len(done.stderr.splitlines()) == 1


@pytest.mark.parametrize(("given", "run"), [([], ["up"]), (["--"], ["up"]),
                                            (["--", "ps", "-a"], ["ps", "-a"]),
                                            (["up", "--abort-on-container-exit"],
                                             ["up", "--abort-on-container-exit"])])
def test_compose_arguments_default_to_up(given: list[str], run: list[str]) -> None:
    assert compose_arguments(given) == run


def test_without_root_it_is_the_hosts_error(monkeypatch: pytest.MonkeyPatch,
                                            capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr(os, "geteuid", lambda: 1000)
    assert cli.main(["containers", "up"]) == EXIT_LINK_ERROR
    assert capsys.readouterr().err == "ied containers: needs root (network namespaces, podman)\n"
    assert cli.main(["containers", "up", "-d"]) == EXIT_BAD_INPUT  # the arguments come first
