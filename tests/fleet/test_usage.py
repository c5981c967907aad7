"""What the benches read off a relay and its process: rejected frames of one subscriber kind
and a process's resident memory."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from ied.fleet.usage import frames_counted, rejected, rss_kib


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
