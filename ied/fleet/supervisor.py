"""Keeping a fleet's relays running while its scenario does, as a substation's IED watchdog
or a container engine's restart policy would, and killing one on purpose to test that.

A relay process that exits while the grid runs (a crash, SIGKILL, any exit) is started
again in its namespace with the same command line, `restart_after` of model time after it
was found gone (0: at once), at most RESTART_LIMIT times per relay and run: one that dies at
every start-up then stays down instead of looping, and the runner says so. Its mark beside
its status socket is removed when it is found gone, as a relay that stops removes it
itself, so the grid stops waiting for it at once (docs/pacing.md).

`--kill R21@100ms` (model time) or `R21@fault+5ms` (from the scenario's fault inception)
sends SIGKILL when the grid's model time reaches that instant, read from the simulator's
board (ied.runtime.pacing): no relay gets a chance to say goodbye.
"""

from __future__ import annotations

import os
import re
import select
import signal
import subprocess
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

from ied.errors import UsageError

RESTART_LIMIT = 3   # restarts per relay and run
KILL_POLL = 0.001   # seconds between looks at the model time while a kill or restart waits
_KILL = re.compile(r"(?P<relay>[A-Za-z0-9_.-]+)@(?:(?P<fault>fault)(?P<sign>[+-])?)?"
                   r"(?P<ms>\d+(?:\.\d*)?)?(?:ms)?")


@dataclass(frozen=True, slots=True)
class Kill:
    """SIGKILL to `relay` once the model time reaches `at_s`."""

    relay: str
    at_s: float


def parse_kill(text: str, fault_inception_s: float | None) -> Kill:
    """`R21@100ms` (model time), `R21@fault`, `R21@fault+5ms` or `R21@fault-20ms` (from the
    scenario's fault inception, None for a scenario without a fault)."""
    found = _KILL.fullmatch(text.strip())
    if found is None or (found["fault"] is None and found["ms"] is None) or (
            found["sign"] is not None and found["ms"] is None):
        raise UsageError(f"--kill {text!r}: expected RELAY@MSms, RELAY@fault or "
                         "RELAY@fault+MSms / RELAY@fault-MSms")
    offset = float(found["ms"] or 0.0) / 1000
    if found["fault"] is None:
        return Kill(found["relay"], offset)
    if fault_inception_s is None:
        raise UsageError(f"--kill {text!r}: the scenario has no fault")
    at = fault_inception_s + (-offset if found["sign"] == "-" else offset)
    if at < 0:
        raise UsageError(f"--kill {text!r}: before the scenario's start")
    return Kill(found["relay"], at)


@dataclass(frozen=True, slots=True)
class Restart:
    """One death of a relay while the grid ran, and what the supervisor did about it."""

    relay: str
    died_at_s: float | None        # model time it was found gone (None: no model time yet)
    returncode: int                # negative: the signal that ended it
    killed: bool                   # by a `--kill` of this run
    attempt: int                   # this relay's deaths so far, this one included
    restarted: bool = False        # False: the limit was reached, or the scenario ended first
    restarted_at_s: float | None = None  # model time it was started again

    @property
    def how(self) -> str:
        if self.returncode < 0:
            return signal.Signals(-self.returncode).name
        return f"exit {self.returncode}"


class Supervisor:
    """Watches the grid and the relays until the grid exits; restarts and kills relays."""

    def __init__(self, procs: dict[str, subprocess.Popen[bytes]],
                 start: Callable[[str, Restart], subprocess.Popen[bytes]],
                 gone: Callable[[str], None], model_time: Callable[[], float | None],
                 progress: Callable[[str], None], *, kills: Sequence[Kill] = (),
                 restart_after: float = 0.0) -> None:
        """`procs` is updated in place with each restarted process; `start(relay, death)`
        starts one again, `gone(relay)` tidies up after one that died."""
        self.procs = procs
        self._start = start
        self._gone = gone
        self._read_model_time = model_time
        self._model_now: float | None = None
        self._progress = progress
        self._kills = sorted(kills, key=lambda k: k.at_s)
        self._killed: set[int] = set()   # pids a kill of ours ended
        self._restart_after = restart_after
        self._waiting: dict[str, Restart] = {}   # relay -> its death, restart not yet due
        self.restarts: list[Restart] = []        # every death, in order, as finally handled

    def _model_time(self) -> float | None:
        """The model time, or the last one read (None before the grid's first sample)."""
        now = self._read_model_time()
        if now is not None:
            self._model_now = now
        return self._model_now

    def watch(self, grid: subprocess.Popen[bytes]) -> int:
        """Until the grid exits; its exit code."""
        watched: dict[int, str | None] = {}
        poller = select.poll()

        def follow(name: str | None, proc: subprocess.Popen[bytes]) -> None:
            fd = os.pidfd_open(proc.pid)
            watched[fd] = name
            poller.register(fd, select.POLLIN)

        follow(None, grid)
        for name, proc in self.procs.items():
            follow(name, proc)
        try:
            while grid.poll() is None:
                timeout = KILL_POLL * 1000 if self._kills or self._waiting else None
                for fd, _ in poller.poll(timeout):
                    name = watched.pop(fd)
                    poller.unregister(fd)
                    os.close(fd)
                    if name is not None:
                        self._died(name)
                now = self._model_time()
                self._kill_due(now)
                for name in [n for n, d in self._waiting.items() if self._due(d, now)]:
                    follow(name, self._restart(self._waiting.pop(name), now))
        finally:
            for fd in watched:
                os.close(fd)
        self.restarts += self._waiting.values()  # the scenario ended before they were due
        self._waiting.clear()
        return grid.returncode

    def _died(self, name: str) -> None:
        proc = self.procs[name]
        returncode = proc.wait()
        now = self._model_time()
        attempt = 1 + sum(r.relay == name for r in self.restarts)
        death = Restart(name, now, returncode, proc.pid in self._killed, attempt)
        self._gone(name)
        at = "" if now is None else f" at model time {now * 1000:.1f} ms"
        if attempt > RESTART_LIMIT:
            self._progress(f"{name} ended ({death.how}){at}; restarted {RESTART_LIMIT} "
                           "times already: it stays down")
            self.restarts.append(death)
            return
        self._progress(f"{name} ended ({death.how}){at}; restart {attempt} of {RESTART_LIMIT}")
        self._waiting[name] = death

    def _due(self, death: Restart, now: float | None) -> bool:
        return now is None or death.died_at_s is None or (
            now >= death.died_at_s + self._restart_after)

    def _restart(self, death: Restart, now: float | None) -> subprocess.Popen[bytes]:
        restart = replace(death, restarted=True, restarted_at_s=now)
        proc = self._start(death.relay, restart)
        self.procs[death.relay] = proc
        self.restarts.append(restart)
        self._progress(f"{death.relay} started again"
                       + ("" if now is None else f" at model time {now * 1000:.1f} ms"))
        return proc

    def _kill_due(self, now: float | None) -> None:
        while self._kills and now is not None and now >= self._kills[0].at_s:
            kill = self._kills.pop(0)
            proc = self.procs[kill.relay]
            if proc.poll() is None:
                self._killed.add(proc.pid)
                proc.send_signal(signal.SIGKILL)
                self._progress(f"killed {kill.relay} with SIGKILL at model time "
                               f"{now * 1000:.1f} ms (--kill at {kill.at_s * 1000:g} ms)")
