"""What the benches read off a relay, its process and the machine: rejected frames of one
subscriber kind, a process's resident memory, the CPU the machine was busy."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

from ied.fleet.usage import (
    busy_cpu_seconds,
    frames_counted,
    machine_cpu_seconds,
    rejected,
    rss_kib,
)


def _vm_rss_kib(pid: int | str) -> int:
    """VmRSS of /proc/<pid>/status: the kernel's other report of the same figure."""
    line = next(line for line in Path(f"/proc/{pid}/status").read_text().splitlines()
                if line.startswith("VmRSS:"))
    return int(line.split()[1])


def test_rejected_counts_every_rejection_reason_and_nothing_else() -> None:
    goose = {"accepted:new-state": 3, "rejected:duplicate": 5, "rejected:truncated": 2,
             "stale:tal-expired": 1}
    assert rejected(goose) == 7
    assert frames_counted({"goose": goose}) == 3 + rejected(goose)


def test_rss_is_the_kernels_vm_rss_of_this_process_and_of_another() -> None:
    assert abs(rss_kib() - _vm_rss_kib("self")) < 1024  # read a moment apart
    held = bytearray(32 * 1024 * 1024)  # 32 MiB, touched below so it is resident
    held[::4096] = b"\x01" * len(held[::4096])
    assert abs(rss_kib(os.getpid()) - _vm_rss_kib(os.getpid())) < 1024
    with subprocess.Popen([sys.executable, "-c", "import sys; sys.stdin.read()"],
                          stdin=subprocess.PIPE) as child:
        try:
            assert 0 < rss_kib(child.pid) < rss_kib()  # the child holds no 32 MiB
        finally:
            child.communicate(b"")


def test_the_machines_busy_cpu_holds_a_process_that_kept_a_cpu_busy() -> None:
    before = machine_cpu_seconds()
    child = subprocess.run([sys.executable, "-c", textwrap.dedent("""
        import time
        end = time.process_time() + 0.3
        while time.process_time() < end:
            pass
        """)], check=True)
    after = machine_cpu_seconds()
    assert child.returncode == 0
    busy = busy_cpu_seconds(before, after)
    assert busy >= 0.3 - 0.05  # a tick either side
    assert busy <= after[1] - before[1]
