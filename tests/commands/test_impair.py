"""`ied impair` and `ied fleet --impair` refuse what they cannot use, before any lab is
built (so without root): a malformed port, a spec out of range, ports that do not run."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from ied.commands.impair import parse_ports
from ied.errors import EXIT_BAD_INPUT, UsageError
from ied.runtime.forwarder import ImpairedPort

REPO = Path(__file__).resolve().parents[2]


def ied(*argv: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "ied", *argv], cwd=REPO, capture_output=True,
                          text=True, timeout=120, check=False,
                          env={**os.environ, "PYTHONPATH": str(REPO)})


def test_ports_name_the_host_and_its_two_interfaces() -> None:
    assert parse_ports(["R12=h2-R12:f2-R12", "GRID=h1-GRID:f1-GRID"]) == [
        ImpairedPort("R12", "h2-R12", "f2-R12"), ImpairedPort("GRID", "h1-GRID", "f1-GRID")]
    for bad in (["R12"], ["R12=a:b:c"], ["R12=a/b:c"], ["R12=" + "x" * 16 + ":y"]):
        with pytest.raises(UsageError, match="NAME=HOST_END:BRIDGE_END"):
            parse_ports(bad)
    with pytest.raises(UsageError, match="each name once"):
        parse_ports(["R12=a:b", "R12=c:d"])


@pytest.mark.parametrize("argv, words", [
    (["impair", "--port", "R12=a:b", "--spec", "loss=120%"], "--spec: loss=1.2"),
    (["fleet", "--relays", "R12,R21", "--impair", "reorder=x"], "--impair: 'reorder=x'"),
    (["fleet", "--relays", "R12,R21", "--impair", "loss=20%", "--impair-ports", "R12,R99"],
     "not running in this scenario: R99"),
    (["fleet", "--relays", "R12,R21", "--baseline"], "go with --impair"),
])
def test_bad_impairment_options_are_exit_2_and_one_line(argv: list[str], words: str) -> None:
    done = ied(*argv)
    assert done.returncode == EXIT_BAD_INPUT, done.stderr
    assert words in done.stderr and len(done.stderr.strip().splitlines()) == 1, done.stderr
