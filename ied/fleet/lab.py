"""A throw-away test network: one Linux bridge in its own namespace and one namespace per host,
each with a veth `eth0` whose peer is a bridge port.

Raw frames then stay inside namespaces this Lab created and destroys again, never on the
machine's real network. Everything is named with a per-Lab token (pid + random) so parallel
labs and test runs do not collide, and cleanup runs on exit, on exceptions and at interpreter
exit. IPv6 is off in every namespace, so captures hold only the traffic a test made.
"""

from __future__ import annotations

import atexit
import contextlib
import json
import os
import re
import secrets
import signal
import subprocess
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from types import TracebackType
from typing import Any, Self

from ied.errors import LinkFailure
from ied.link.base import LinkError
from ied.link.netns import enter_netns
from ied.link.pcap import PcapError, PcapReader
from ied.link.raw import DEFAULT_ETHERTYPES, DEFAULT_RING_BYTES, RawLink
from ied.runtime.child_output import LineReader, ProcessLineError
from ied.runtime.termination import deferred

BRIDGE = "br0"
HOST_IFACE = "eth0"
READY_TIMEOUT = 10.0  # seconds for a link or a capture to come up
STOP_TIMEOUT = 5.0  # seconds a process gets to exit after a signal
_NAME = re.compile(r"[A-Za-z0-9_.-]{1,32}")
_IFNAMSIZ = 15
# In immediate mode libpcap gives every frame a ring slot of snapshot length: the default
# 256 KiB snaplen and 2 MiB buffer hold only 8 frames, so a burst would be dropped.
_RING = ("-s", "4096", "-B", "16384")


def _cpu_mask(cpu: int) -> str:
    """A sysfs CPU bitmap with one CPU set: comma-separated 32-bit hex words, highest first."""
    words = []
    bits = 1 << cpu
    while True:
        words.append(f"{bits & 0xFFFFFFFF:08x}")
        bits >>= 32
        if not bits:
            return ",".join(reversed(words))


class LabError(LinkFailure):
    """Setting up or tearing down the lab failed, or a process in it did; the message names
    the command and why. The host's network, not the input (exit 3)."""


def _run(argv: Sequence[str], stdin: str | None = None) -> str:
    try:
        done = subprocess.run(argv, input=stdin, capture_output=True, text=True, check=False)
    except OSError as exc:
        raise LabError(f"{argv[0]}: {exc.strerror}") from None
    if done.returncode != 0:
        reason = done.stderr.strip().splitlines()
        raise LabError(f"{' '.join(argv)}: {reason[0] if reason else f'exit {done.returncode}'}")
    return done.stdout


def remove_stale_labs(prefix: str = "ied") -> list[str]:
    """Delete the namespaces of labs whose process is gone (killed before it could clean up:
    SIGKILL, or SIGTERM without a handler) and return their names. Lab names carry the pid
    of their creator, so a live lab is never touched."""
    pattern = re.compile(rf"{re.escape(prefix)}-(\d+)-[0-9a-f]{{4}}(?:-.+)?")
    removed = []
    for line in _run(["ip", "netns", "list"]).splitlines():
        name = line.split(" ", 1)[0]
        found = pattern.fullmatch(name)
        if found is None:
            continue
        try:
            os.kill(int(found.group(1)), 0)
            continue  # its creator still runs
        except ProcessLookupError:
            pass
        except PermissionError:
            continue  # alive, owned by someone else
        _run(["ip", "netns", "del", name])
        removed.append(name)
    return removed


def wait_until(ready: Callable[[], bool], what: str, timeout: float = READY_TIMEOUT,
               interval: float = 0.005) -> None:
    """Poll a state that has no event to wait on (link readiness, a relay's counters), every
    `interval` s up to a deadline."""
    deadline = time.monotonic() + timeout
    while not ready():
        if time.monotonic() > deadline:
            raise LabError(f"{what} not ready after {timeout:g} s")
        time.sleep(interval)


def stop_process(proc: subprocess.Popen[Any], sig: int = signal.SIGTERM) -> None:
    """Signal a process we started (its whole session when it has one) and reap it."""
    if proc.poll() is not None:
        return
    own_group = os.getpgid(proc.pid) == proc.pid
    for signum in (sig, signal.SIGKILL):
        with contextlib.suppress(ProcessLookupError):
            if own_group:
                os.killpg(proc.pid, signum)
            else:
                proc.send_signal(signum)
        try:
            proc.wait(STOP_TIMEOUT)
            return
        except subprocess.TimeoutExpired:
            continue


def _mac_text(mac: bytes | str) -> str:
    raw = bytes.fromhex(mac.replace(":", "").replace("-", "")) if isinstance(mac, str) else mac
    if len(raw) != 6 or not raw[0] & 1:
        raise ValueError(f"{mac!r} is not a multicast MAC address")
    return raw.hex(":")


@dataclass(frozen=True)
class CaptureStats:
    """tcpdump's own count at exit: captured < received means frames were lost at stop."""

    captured: int
    received: int
    dropped: int


class Capture:
    """A running tcpdump in the bridge namespace; stop() ends it with SIGINT and waits, so
    everything it has taken reaches the file."""

    def __init__(self, lab: Lab, path: Path, iface: str) -> None:
        self.path = path
        self.iface = iface
        self.stats: CaptureStats | None = None
        argv = ["tcpdump", "-i", iface, "--immediate-mode", "-U", "-n", "-Z", "root", *_RING]
        self._proc = lab.popen(lab.bridge_netns, [*argv, "-w", str(path)], stderr=subprocess.PIPE)
        self._stderr = self._await_listening()

    def _await_listening(self) -> str:
        """tcpdump's stderr up to its "listening on" line; its counts at exit follow."""
        assert self._proc.stderr is not None
        lines = LineReader(self._proc.stderr, "tcpdump", self._proc)
        try:
            lines.expect(lambda line: "listening on" in line, READY_TIMEOUT)
        except ProcessLineError as exc:
            stop_process(self._proc, signal.SIGINT)
            raise LabError(f"tcpdump on {self.iface} did not start: {exc}") from None
        return lines.so_far()

    def packet_count(self) -> int:
        """Complete packets in the file so far (the tail may be mid-write)."""
        count = 0
        try:
            with PcapReader(self.path) as reader:
                for _ in reader:
                    count += 1
        except PcapError:
            pass
        return count

    def wait_for(self, count: int, timeout: float = READY_TIMEOUT) -> None:
        """Block until the file holds at least count packets, so stop() loses none of them."""
        wait_until(
            lambda: self.packet_count() >= count, f"{count} packets in {self.path}", timeout
        )

    def _drained(self) -> bool:
        """tcpdump sleeps in poll() only when its ring is empty: libpcap in immediate mode uses
        TPACKET_V2, whose poll reports every filled slot at once. Frames the kernel already
        delivered then are in the file; SIGINT before that would discard them."""
        proc = Path(f"/proc/{self._proc.pid}")
        try:
            state = (proc / "stat").read_text().rsplit(")", 1)[1].split()[0]
            wchan = (proc / "wchan").read_text()
        except OSError:
            return True  # already gone
        return state == "S" and ("poll" in wchan or wchan == "0")  # "0": wchan hidden

    def stop(self) -> CaptureStats:
        if self.stats is None:
            if self._proc.poll() is None:
                # Under traffic that never pauses, stop anyway: later frames are not wanted.
                with contextlib.suppress(LabError):
                    wait_until(self._drained, f"tcpdump on {self.iface} to drain", STOP_TIMEOUT)
                self._proc.send_signal(signal.SIGINT)
            try:
                _, rest = self._proc.communicate(timeout=STOP_TIMEOUT)
            except subprocess.TimeoutExpired:
                stop_process(self._proc, signal.SIGKILL)
                raise LabError(f"tcpdump on {self.iface} did not stop on SIGINT") from None
            text = self._stderr + (rest or b"").decode(errors="replace")

            def number(label: str) -> int:
                found = re.search(rf"(\d+) packets? {label}", text)
                return int(found.group(1)) if found else 0

            self.stats = CaptureStats(
                number("captured"), number("received by filter"), number("dropped by kernel")
            )
        return self.stats

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.stop()


class Host:
    """One station: a namespace whose `eth0` is plugged into the lab bridge."""

    def __init__(self, lab: Lab, name: str, netns: str, port: str, mac: bytes,
                 impaired_ends: tuple[str, str] | None = None) -> None:
        self.name = name
        self.netns = netns
        self.iface = HOST_IFACE
        self.port = port  # the bridge port this host's frames enter by (its MDB entries)
        self.mac = mac
        # (towards the host, towards the bridge port): the impairment stage's two
        # interfaces in the bridge namespace, for a host added with impaired=True
        self.impaired_ends = impaired_ends
        self._lab = lab

    def popen(self, argv: Sequence[str], **kw: Any) -> subprocess.Popen[Any]:
        """Start a process inside this host's namespace; the lab stops it on exit."""
        return self._lab.popen(self.netns, argv, **kw)

    def socket(
        self,
        ethertypes: tuple[int, ...] = DEFAULT_ETHERTYPES,
        ring_bytes: int = DEFAULT_RING_BYTES,
    ) -> RawLink:
        """A RawLink on this host's eth0, opened from the calling thread; the lab closes it on
        exit if the caller has not."""
        with enter_netns(self.netns):
            link = RawLink(self.iface, ethertypes, ring_bytes=ring_bytes)
        self._lab._links.append(link)
        return link

    def __repr__(self) -> str:
        return f"Host({self.name!r}, netns={self.netns!r}, mac={self.mac.hex(':')})"


class Lab:
    """Context manager owning a bridge namespace, the host namespaces, their processes and the
    sockets opened through them."""

    def __init__(self, prefix: str = "ied") -> None:
        if not _NAME.fullmatch(prefix):
            raise ValueError(f"invalid lab prefix {prefix!r}")
        self.token = f"{os.getpid()}-{secrets.token_hex(2)}"  # see remove_stale_labs()
        self.bridge_netns = f"{prefix}-{self.token}"
        self.bridge = BRIDGE
        self.hosts: dict[str, Host] = {}
        self._namespaces: list[str] = []
        self._processes: list[subprocess.Popen[Any]] = []
        self._captures: list[Capture] = []
        self._links: list[RawLink] = []
        self._snooping = False
        atexit.register(self.close)
        try:
            self._add_netns(self.bridge_netns)
            _run(["ip", "-n", self.bridge_netns, "link", "add", BRIDGE, "type", "bridge"])
            _run(["ip", "-n", self.bridge_netns, "link", "set", BRIDGE, "up"])
        except BaseException:
            self.close()
            raise

    @property
    def namespaces(self) -> list[str]:
        """Every namespace this lab created and has not deleted yet."""
        return list(self._namespaces)

    def _add_netns(self, name: str) -> None:
        _run(["ip", "netns", "add", name])
        self._namespaces.append(name)
        try:
            with enter_netns(name):
                # The bridge joins 224.0.0.106 when it comes up and reports it with IGMP;
                # no reports for link-local groups keeps captures to the test's traffic.
                Path("/proc/sys/net/ipv4/igmp_link_local_mcast_reports").write_text("0")
                for scope in ("all", "default"):
                    Path(f"/proc/sys/net/ipv6/conf/{scope}/disable_ipv6").write_text("1")
        except FileNotFoundError:
            pass  # kernel without IPv6: nothing to silence
        except (OSError, LinkError) as exc:
            raise LabError(f"cannot disable IPv6 in {name}: {exc}") from None
        _run(["ip", "-n", name, "link", "set", "lo", "up"])

    def add_host(self, name: str, impaired: bool = False) -> Host:
        """A host namespace with eth0 plugged into the bridge. `impaired`: through two veth
        pairs instead of one, host eth0 - h<n> and f<n> - bridge port p<n>, with h<n> and
        f<n> left unconnected in the bridge namespace for the impairment stage to join
        (ied.fleet.impaired); until it runs, nothing crosses."""
        if not _NAME.fullmatch(name):
            raise ValueError(f"host name {name!r}: use 1-32 of A-Z a-z 0-9 _ . -")
        if name in self.hosts:
            raise ValueError(f"host {name!r} already exists in this lab")
        netns = f"{self.bridge_netns}-{name}"
        number = len(self.hosts) + 1
        port = f"p{number}-{name}"[:_IFNAMSIZ]
        self._add_netns(netns)
        # Run inside the bridge namespace and create the peer straight in the host namespace,
        # so no interface ever appears in the root namespace, even for a moment.
        br = ["ip", "-n", self.bridge_netns, "link"]
        ends = ((f"h{number}-{name}"[:_IFNAMSIZ], f"f{number}-{name}"[:_IFNAMSIZ])
                if impaired else None)
        _run([*br, "add", port if ends is None else ends[0], "type", "veth", "peer", "name",
              HOST_IFACE, "netns", netns])
        if ends is not None:  # the bridge port's veth ends at the forwarder, not the host
            _run([*br, "add", port, "type", "veth", "peer", "name", ends[1]])
            for end in ends:
                _run([*br, "set", end, "up"])
        _run([*br, "set", port, "master", BRIDGE, "up"])
        _run(["ip", "-n", netns, "link", "set", HOST_IFACE, "up"])
        info: dict[str, Any] = {}

        def host_up() -> bool:
            info.update(json.loads(_run(["ip", "-n", netns, "-j", "link", "show", HOST_IFACE]))[0])
            return info.get("operstate") == "UP"

        def port_forwarding() -> bool:
            shown = json.loads(_run(["bridge", "-n", self.bridge_netns, "-j", "link", "show"]))
            return any(p.get("ifname") == port and p.get("state") == "forwarding" for p in shown)

        wait_until(host_up, f"{netns} {HOST_IFACE}")
        wait_until(port_forwarding, f"bridge port {port}")
        host = Host(self, name, netns, port, bytes.fromhex(info["address"].replace(":", "")),
                    ends)
        self.hosts[name] = host
        return host

    def add_mdb(self, host: Host, group_mac: bytes | str) -> None:
        """Forward frames for a multicast group to this host's port only (plus any other port
        given its own entry), as a managed switch with static multicast entries would."""
        group = _mac_text(group_mac)
        if not self._snooping:
            bridge_type = ["type", "bridge", "mcast_snooping", "1"]
            _run(["ip", "-n", self.bridge_netns, "link", "set", BRIDGE, *bridge_type])
            self._snooping = True
        entry = ["dev", BRIDGE, "port", host.port, "grp", group, "permanent"]
        _run(["bridge", "-n", self.bridge_netns, "mdb", "add", *entry])

    def forward_on_last_cpu(self, host: Host) -> str | None:
        """Let the bridge forward this host's frames on the machine's last CPU (RPS on its
        port) instead of in the sending process's system call; the CPU mask, or None where
        the kernel has no RPS (the frames then go as before).
        For a host that sends to many ports (the grid: 14 frames a sample, delivered to 40
        relays, which the kernel wakes one by one) that delivery was most of its time; the
        host now goes on with its next sample while another CPU delivers. One CPU, so the
        host's frames keep the order it sent them in (one backlog queue), as before."""
        mask = _cpu_mask((os.cpu_count() or 1) - 1)
        path = f"/sys/class/net/{host.port}/queues/rx-0/rps_cpus"
        try:
            _run(["ip", "netns", "exec", self.bridge_netns, "tee", path], stdin=mask)
        except LabError:
            return None
        return mask

    def bridge_command(self, argv: Sequence[str]) -> str:
        """Run `ip`, `tc` or `bridge` on the bridge namespace (their `-n` option); its
        output, or LabError with the command's reason."""
        return _run([argv[0], "-n", self.bridge_netns, *argv[1:]])

    def popen(self, netns: str, argv: Sequence[str], **kw: Any) -> subprocess.Popen[Any]:
        """Start argv in one of this lab's namespaces, in its own session so that stopping it
        also stops whatever it spawned."""
        if netns not in self._namespaces:
            raise LabError(f"{netns!r} is not a namespace of this lab")
        kw.setdefault("start_new_session", True)
        kw.setdefault("stdin", subprocess.DEVNULL)
        with deferred():  # a SIGTERM exits once the lab knows the child (ied.runtime.termination)
            try:
                proc = subprocess.Popen(["ip", "netns", "exec", netns, *argv], **kw)
            except OSError as exc:
                raise LabError(f"cannot start {argv[0]} in {netns}: {exc.strerror}") from None
            self._processes.append(proc)
        return proc

    def capture(self, path: str | os.PathLike[str], host: Host | None = None) -> Capture:
        """Record with tcpdump on the bridge (all traffic) or on one host's bridge port; returns
        once tcpdump is listening."""
        cap = Capture(self, Path(path), host.port if host else self.bridge)
        self._captures.append(cap)
        return cap

    def close(self) -> None:
        """Stop captures and processes, close sockets, delete namespaces; safe to repeat. A
        Ctrl-C or SIGTERM meanwhile (a user pressing it again while the lab stops) takes
        effect once all of it is done, not halfway with namespaces left."""
        with deferred():
            self._close()

    def _close(self) -> None:
        atexit.unregister(self.close)
        problems: list[str] = []
        for cap in self._captures:
            try:
                cap.stop()
            except LabError as exc:
                problems.append(str(exc))
        self._captures.clear()
        for proc in self._processes:
            stop_process(proc)
        self._processes.clear()
        for link in self._links:
            link.close()
        self._links.clear()
        while self._namespaces:
            name = self._namespaces.pop()
            try:
                _run(["ip", "netns", "del", name])
            except LabError as exc:
                problems.append(str(exc))
        if problems:
            raise LabError("lab cleanup: " + "; ".join(problems))

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        try:
            self.close()
        except LabError as cleanup:
            if exc is None:
                raise
            exc.add_note(str(cleanup))  # keep the original failure in front
