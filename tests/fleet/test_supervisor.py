"""The fleet's supervisor without a lab: `--kill` specs, and real child processes that die
(restarted up to the limit, then left down) or are killed at a model instant."""

from __future__ import annotations

import subprocess
import sys

import pytest

from ied.errors import UsageError
from ied.fleet.supervisor import RESTART_LIMIT, Kill, Restart, Supervisor, parse_kill


@pytest.mark.parametrize(("text", "inception", "at"), [
    ("R21@100ms", None, 0.1),
    ("R21@100", 2.0, 0.1),
    ("R21@fault", 2.0, 2.0),
    ("R21@fault+5ms", 2.0, 2.005),
    ("R21@fault-20ms", 2.0, 1.98),
    ("R21@fault+0.5ms", 0.1, 0.1005),
])
def test_a_kill_is_a_model_instant(text: str, inception: float | None, at: float) -> None:
    kill = parse_kill(text, inception)
    assert kill.relay == "R21"
    assert kill.at_s == pytest.approx(at)


@pytest.mark.parametrize(("text", "inception", "says"), [
    ("R21", 2.0, "expected RELAY@"),
    ("R21@", 2.0, "expected RELAY@"),
    ("R21@fault+", 2.0, "expected RELAY@"),
    ("R21@soon", 2.0, "expected RELAY@"),
    ("R21@fault", None, "no fault"),
    ("R21@fault-3000ms", 2.0, "before the scenario's start"),
])
def test_a_bad_kill_says_what_is_wrong(text: str, inception: float | None, says: str) -> None:
    with pytest.raises(UsageError, match=says):
        parse_kill(text, inception)


def _child(code: str) -> subprocess.Popen[bytes]:
    return subprocess.Popen([sys.executable, "-c", code], stdin=subprocess.PIPE)


WAIT_FOR_STDIN = "import sys; sys.stdin.read()"  # lives until its stdin is closed


def test_a_relay_that_keeps_dying_is_restarted_up_to_the_limit_then_left_down() -> None:
    """It exits 3 at every start; the grid ends once the supervisor has given up on it."""
    grid = _child(WAIT_FOR_STDIN)
    started: list[Restart] = []
    gone: list[str] = []

    def start(name: str, death: Restart) -> subprocess.Popen[bytes]:
        started.append(death)
        return _child("raise SystemExit(3)")

    def tidy(name: str) -> None:
        gone.append(name)
        if len(gone) > RESTART_LIMIT:
            grid.stdin.close()  # type: ignore[union-attr]

    supervisor = Supervisor({"R21": _child("raise SystemExit(3)")}, start, tidy,
                            lambda: 0.5, lambda _: None)
    assert supervisor.watch(grid) == 0
    assert len(started) == RESTART_LIMIT
    assert gone == ["R21"] * (RESTART_LIMIT + 1)
    assert [(r.attempt, r.restarted, r.returncode) for r in supervisor.restarts] == [
        *((n, True, 3) for n in range(1, RESTART_LIMIT + 1)), (RESTART_LIMIT + 1, False, 3)]
    assert {r.how for r in supervisor.restarts} == {"exit 3"}


def test_a_kill_waits_for_its_model_instant_and_the_restart_for_its_delay() -> None:
    grid = _child(WAIT_FOR_STDIN)
    relay = _child(WAIT_FOR_STDIN)
    clock = iter(float(n) for n in range(1000))   # one model second per look
    readings: list[float] = []

    def model_time() -> float:
        readings.append(next(clock))
        return readings[-1]

    again: list[subprocess.Popen[bytes]] = []

    def start(name: str, death: Restart) -> subprocess.Popen[bytes]:
        grid.stdin.close()  # type: ignore[union-attr]
        again.append(_child(WAIT_FOR_STDIN))
        return again[-1]

    supervisor = Supervisor({"R21": relay}, start, lambda _: None, model_time, lambda _: None,
                            kills=[Kill("R21", 3.0)], restart_after=4.0)
    try:
        supervisor.watch(grid)
    finally:
        for proc in again:
            proc.kill()
            proc.wait()
    assert supervisor.procs["R21"] is again[0]
    (death,) = supervisor.restarts
    assert relay.returncode == -9 and death.killed and death.how == "SIGKILL"
    assert death.died_at_s is not None and death.died_at_s >= 3.0
    assert death.restarted_at_s is not None
    assert death.restarted_at_s >= death.died_at_s + 4.0
