"""What a fleet run costs the host, read from /proc: CPU seconds per process session (a
process started through `ip netns exec` and whatever it spawned), a process's resident
memory, frames a relay counted or rejected, and how idle the machine was. Linux only; the
lab is Linux only too."""

from __future__ import annotations

import os
import time
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path

from ied.supervision import Kind

_TICKS = os.sysconf("SC_CLK_TCK")
_CPUS = os.cpu_count() or 1
_CPUIDLE_TIMES = sorted(Path("/sys/devices/system/cpu").glob("cpu[0-9]*/cpuidle/state*/time"))
_PAGE_KIB = os.sysconf("SC_PAGE_SIZE") // 1024


def session_cpu_seconds(sessions: Iterable[int]) -> dict[int, float]:
    """User + system CPU seconds of every live process in each session, by session id."""
    return {sid: user + system for sid, (user, system) in session_cpu_split(sessions).items()}


def session_cpu_split(sessions: Iterable[int]) -> dict[int, tuple[float, float]]:
    """(user, system) CPU seconds of every live process in each session, by session id."""
    wanted = set(sessions)
    totals = dict.fromkeys(wanted, (0.0, 0.0))
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
        except OSError:  # gone meanwhile
            continue
        fields = stat[stat.rindex(")") + 2:].split()  # after "pid (comm) "
        sid = int(fields[3])
        if sid in wanted:
            user, system = totals[sid]
            totals[sid] = (user + int(fields[11]) / _TICKS, system + int(fields[12]) / _TICKS)
    return totals


def rss_kib(pid: int | None = None) -> int:
    """Resident set size of process `pid` (by default this one) now, in KiB."""
    statm = Path(f"/proc/{'self' if pid is None else pid}/statm").read_text()
    return int(statm.split()[1]) * _PAGE_KIB


def machine_cpu_seconds() -> tuple[float, float]:
    """(idle, all) CPU seconds of the machine's CPUs so far: idle share = d(idle) / d(all).
    Idle is the CPUs' measured residency in their idle states (cpuidle), all the CPUs times
    the monotonic clock. /proc/stat only samples its counters at the tick on this VM (its
    haltpoll idle polls before it halts), and a fleet of processes busy for 20 us at a time
    looked 0.2 to 2 cores busy by chance there, less than the processes' own CPU in some
    runs; cpuidle gave 0.98-1.06 for the same floor. Without cpuidle, /proc/stat's."""
    if not _CPUIDLE_TIMES:
        return _proc_stat_cpu_seconds()
    idle_us = sum(int(state.read_text()) for state in _CPUIDLE_TIMES)
    return idle_us / 1e6, time.monotonic() * _CPUS


def _proc_stat_cpu_seconds() -> tuple[float, float]:
    values = [int(v) for v in Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:]]
    return (values[3] + values[4]) / _TICKS, sum(values[:8]) / _TICKS  # idle + iowait


def busy_cpu_seconds(before: tuple[float, float], after: tuple[float, float]) -> float:
    """CPU seconds all CPUs were busy between two `machine_cpu_seconds()` readings: every
    process's, and the kernel's that no process is charged for (frames it forwards on a
    CPU that was idle)."""
    return (after[1] - before[1]) - (after[0] - before[0])


def frames_counted(counters: Mapping[str, Mapping[str, int]]) -> int:
    """Frames a relay's subscribers looked at: each ends accepted or rejected exactly once."""
    return sum(n for counts in counters.values() for key, n in counts.items()
               if key.startswith(("accepted:", "rejected:")))


def rejected(counts: Mapping[str, int]) -> int:
    """Frames one kind of a relay's subscribers ("goose" or "sv") rejected, for any reason."""
    return sum(n for key, n in counts.items() if key.startswith(f"{Kind.REJECTED}:"))


@dataclass(frozen=True, slots=True)
class Usage:
    """The cost of the part of a run between two readings."""

    wall_s: float
    idle_share: float                 # of all CPUs
    cpu_s: dict[str, float]           # per process name
    frames: dict[str, int]            # per process name, where counted
