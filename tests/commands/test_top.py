"""`ied top` on a running fleet, read from a pseudo-terminal as a user would see it."""

from __future__ import annotations

import fcntl
import os
import re
import select
import signal
import struct
import subprocess
import sys
import termios
import time
from pathlib import Path

import pytest

from ied.relay.status import query

REPO = Path(__file__).resolve().parents[2]
RELAYS = ("R12", "R21")
ANSI = re.compile(r"\x1b\[[0-9;?]*[A-Za-z]")
TIMEOUT = 60.0


def _answering(run_dir: Path) -> bool:
    try:
        return all(query(run_dir / f"{r}.sock", timeout=0.5)["sample_time_s"] is not None
                   for r in RELAYS)
    except (OSError, ValueError):
        return False


def _screen_rows(text: str) -> dict[str, list[str]]:
    """The last drawn row of each relay, as its cells."""
    rows: dict[str, list[str]] = {}
    for line in ANSI.sub("", text).replace("\r", "\n").splitlines():
        cells = [c.strip() for c in line.split("│")]
        if len(cells) > 3 and cells[1] in RELAYS:
            rows[cells[1]] = cells[1:-1]
    return rows


@pytest.mark.netns
def test_top_shows_the_running_relays_and_their_counters_move(
        lab_tools: None, tmp_path: Path) -> None:
    scenario = tmp_path / "steady.yaml"
    scenario.write_text("name: steady\nduration_ms: 15000\n")
    out = tmp_path / "out"
    fleet = subprocess.Popen([sys.executable, "-m", "ied", "fleet", "--relays", ",".join(RELAYS),
                              "--scenario", str(scenario), "--out", str(out)], cwd=REPO,
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + TIMEOUT
        while not _answering(out / "run"):
            assert fleet.poll() is None, fleet.stderr.read() if fleet.stderr else ""
            assert time.monotonic() < deadline, "the relays never answered"
            time.sleep(0.2)
        main, sub = os.openpty()
        fcntl.ioctl(sub, termios.TIOCSWINSZ, struct.pack("HHHH", 30, 160, 0, 0))
        top = subprocess.Popen([sys.executable, "-m", "ied", "top", "--run-dir",
                                str(out / "run"), "--interval", "0.3"], cwd=REPO,
                               stdin=sub, stdout=sub, stderr=sub, close_fds=True,
                               env={**os.environ, "TERM": "xterm-256color"})
        os.close(sub)
        seen, counts = "", []
        deadline = time.monotonic() + TIMEOUT
        while len(counts) < 2 and time.monotonic() < deadline:
            ready, _, _ = select.select([main], [], [], 1.0)
            if ready:
                seen += os.read(main, 65536).decode(errors="replace")
                rows = _screen_rows(seen)
                if set(rows) == set(RELAYS):
                    sv = int(rows["R12"][-1].split("/")[0])
                    if not counts or sv > counts[-1]:
                        counts.append(sv)
        top.send_signal(signal.SIGINT)
        # Read on while it stops: its last redraw must not block on a full terminal.
        deadline = time.monotonic() + TIMEOUT
        while top.poll() is None and time.monotonic() < deadline:
            if select.select([main], [], [], 0.2)[0]:
                try:
                    seen += os.read(main, 65536).decode(errors="replace")
                except OSError:  # the last writer closed the terminal
                    break
        assert top.wait(timeout=10) == 0
        os.close(main)
    finally:
        fleet.wait(timeout=300)
    assert fleet.returncode == 0
    rows = _screen_rows(seen)
    assert "ied top: 2 relays in" in ANSI.sub("", seen)
    for relay in RELAYS:
        state, group = rows[relay][1], rows[relay][2]
        assert state == "IDLE" and group.isdigit(), rows[relay]
    assert len(counts) == 2 and counts[1] > counts[0], "the SV counter did not move"
    assert "Traceback" not in seen
