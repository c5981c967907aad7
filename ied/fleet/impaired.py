"""The impairment stage in a lab: `ied impair` in the bridge namespace, between the hosts
added with `impaired=True` and their bridge ports.

Only what the spec impairs goes through the process: GOOSE, and Sampled Values only when
asked (`sv=1`). Otherwise SV crosses in the kernel, redirected from one veth end to the other
by a tc u32 filter with a mirred action (this kernel has those, not netem), so a Python
process does not copy thousands of samples a second. Nothing else crosses an impaired port.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import IO

from ied.fleet.lab import Host, Lab, LabError, stop_process
from ied.fleet.usage import session_cpu_seconds
from ied.link.impairment import ImpairmentSpec
from ied.runtime.child_output import LogFollower, ProcessLineError, has_event, parse_json_line
from ied.runtime.log_events import IMPAIRMENT_RUNNING, IMPAIRMENT_STOPPED
from ied.sv.stream import SV_ETHERTYPE

# The stage stands for the network: like the simulator it must not queue behind 40 relays.
STAGE_NICE = "-15"
STATUS_MARGIN_MS = 20.0  # the stage's scheduling on a busy host, beyond its delays
START_TIMEOUT = 60.0  # seconds for its "impairment running", as a relay's in a fleet run


@dataclass(frozen=True, slots=True)
class ImpairmentPlan:
    """What a fleet run impairs: `spec` on the ports of `hosts` (None: every host, the
    grid-state publisher's too), each port and direction seeded from `seed`."""

    spec: ImpairmentSpec
    hosts: frozenset[str] | None = None
    seed: int = 1

    def ports_of(self, hosts: Sequence[str]) -> list[str]:
        return [h for h in hosts if self.hosts is None or h in self.hosts]

    def status_wait_ms(self) -> float:
        """How long the grid waits for a relay's status (`ied grid --status-wait`): the
        longest the stage holds one on its way (two ports when both directions are
        impaired), and a margin for the stage's own scheduling. One not there by then was
        lost, and is not coming."""
        hops = 2 if self.spec.direction == "both" else 1
        return hops * (self.spec.delay_ms + self.spec.jitter_ms) + STATUS_MARGIN_MS


def _bypass(lab: Lab, src: str, dst: str, ethertype: int) -> None:
    """Frames of `ethertype` arriving on `src` leave by `dst`, in the kernel. u32 offsets
    count from the network header: the EtherType is the 2 bytes before it (the kernel has
    already moved a VLAN tag into the packet's metadata)."""
    lab.bridge_command(["tc", "qdisc", "replace", "dev", src, "clsact"])
    lab.bridge_command(["tc", "filter", "add", "dev", src, "ingress", "protocol", "all",
                        "u32", "match", "u16", f"0x{ethertype:04x}", "0xffff", "at", "-2",
                        "action", "mirred", "egress", "redirect", "dev", dst])


class ImpairmentStage:
    """The stage's process, started and running once constructed; it logs to `log` (JSON
    lines: "impairment running" once its sockets are open, "impairment stopped" with its
    counters at the end)."""

    def __init__(self, lab: Lab, hosts: Sequence[Host], spec: ImpairmentSpec, seed: int,
                 log: Path, timeout: float = START_TIMEOUT) -> None:
        ports = []
        for host in hosts:
            if host.impaired_ends is None:
                raise LabError(f"{host.name} was not added with impaired=True")
            host_end, bridge_end = host.impaired_ends
            if not spec.sv:
                _bypass(lab, host_end, bridge_end, SV_ETHERTYPE)
                _bypass(lab, bridge_end, host_end, SV_ETHERTYPE)
            ports += ["--port", f"{host.name}={host_end}:{bridge_end}"]
        self.log = log
        self._file: IO[bytes] = log.open("wb")
        argv = ["nice", "-n", STAGE_NICE, sys.executable, "-m", "ied", "impair", *ports,
                "--spec", spec.text(), "--seed", str(seed)]
        try:
            self.proc = lab.popen(lab.bridge_netns, argv, stdout=self._file,
                                  stderr=self._file)
        except LabError:
            self._file.close()
            raise
        try:
            LogFollower(log, self.proc).expect(has_event(IMPAIRMENT_RUNNING), timeout)
        except ProcessLineError as exc:
            self.stop()
            raise LabError(str(exc)) from None

    def stop(self) -> float:
        """End the process (SIGTERM: it logs its counters) and return its CPU seconds."""
        cpu_s = session_cpu_seconds([self.proc.pid])[self.proc.pid]
        stop_process(self.proc)
        self._file.close()
        return cpu_s

    def counters(self) -> dict[str, dict[str, dict[str, float]]]:
        """What the stage did (port -> direction -> counter), from its last line: after
        stop()."""
        stopped = has_event(IMPAIRMENT_STOPPED)
        for line in self.log.read_text(errors="replace").splitlines():
            if stopped(line):
                return parse_json_line(line)["counters"]  # type: ignore[index]
        raise LabError(f"the impairment stage left no counters (see {self.log})")
