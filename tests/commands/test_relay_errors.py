"""`ied relay` refuses bad configuration and a missing interface with one line and its own
exit code (2 configuration, 3 link), never a traceback."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from ied.fleet.lab import Lab

REPO = Path(__file__).resolve().parents[2]
SCD = REPO / "scl" / "microgrid.scd"


def relay(*args: str, netns: Lab | None = None, host: str | None = None
          ) -> subprocess.CompletedProcess[str]:
    argv = [sys.executable, "-m", "ied", "relay", *args]
    if netns is not None and host is not None:
        argv = ["ip", "netns", "exec", netns.hosts[host].netns, *argv]
    return subprocess.run(argv, cwd=REPO, capture_output=True, text=True, timeout=60,
                          check=False)


def assert_one_line(done: subprocess.CompletedProcess[str], code: int, words: str) -> None:
    assert done.returncode == code, done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and words in lines[0], done.stderr
    assert "Traceback" not in done.stderr


def test_wrong_ied_name(tmp_path: Path) -> None:
    assert_one_line(relay("--scl", str(SCD), "--ied", "R99", "--iface", "eth0"), 2, "R99")


def test_broken_scl_file(tmp_path: Path) -> None:
    broken = tmp_path / "broken.scd"
    broken.write_text(SCD.read_text()[:5000])
    assert_one_line(relay("--scl", str(broken), "--ied", "R12", "--iface", "eth0"), 2,
                    "broken.scd")


def test_missing_scl_file(tmp_path: Path) -> None:
    assert_one_line(relay("--scl", str(tmp_path / "none.scd"), "--ied", "R12",
                          "--iface", "eth0"), 2, "none.scd")


@pytest.mark.netns
def test_missing_interface(lab: Lab) -> None:
    lab.add_host("r")
    done = relay("--scl", str(SCD), "--ied", "R12", "--iface", "nope0", "--status-socket",
                 "/tmp/ied-test-nope.sock", netns=lab, host="r")
    assert_one_line(done, 3, "nope0")


def test_root_namespace_is_refused() -> None:
    """The machine's real interface: without --allow-root-namespace the relay refuses it
    before any socket exists (exit 3), so nothing is sent."""
    done = relay("--scl", str(SCD), "--ied", "R12", "--iface", "eth0",
                 "--status-socket", "/tmp/ied-test-root.sock")
    assert_one_line(done, 3, "root network namespace")
