from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from ied.fleet import lab as lab_module
from ied.fleet.lab import Lab, _cpu_mask, remove_stale_labs
from ied.link.base import LinkError
from ied.link.netns import NETNS_DIR
from ied.link.pcap import read_pcap
from ied.runtime.termination import sigterm_unwinds

pytestmark = pytest.mark.netns

GOOSE_GROUP = bytes.fromhex("010ccd010001")
SV_GROUP = bytes.fromhex("010ccd040001")


def listed_namespaces() -> set[str]:
    out = subprocess.run(["ip", "netns", "list"], capture_output=True, text=True, check=True)
    return {line.split()[0] for line in out.stdout.splitlines() if line.strip()}


def goose(dst: bytes, src: bytes, payload: bytes, tag: bytes = b"") -> bytes:
    return dst + src + tag + b"\x88\xb8" + payload.ljust(46, b"\x00")


def test_hosts_get_their_own_namespaces_with_eth0_on_the_bridge(lab: Lab) -> None:
    a, b = lab.add_host("a"), lab.add_host("b")
    assert set(lab.namespaces) == {lab.bridge_netns, a.netns, b.netns}
    assert set(lab.namespaces) <= listed_namespaces()
    assert a.iface == b.iface == "eth0" and a.mac != b.mac
    ports = subprocess.run(
        ["bridge", "-n", lab.bridge_netns, "link", "show"], capture_output=True, text=True
    ).stdout
    assert a.port in ports and b.port in ports and len(a.port) <= 15


def test_two_labs_do_not_collide(lab: Lab) -> None:
    with Lab() as other:
        assert other.add_host("a").netns != lab.add_host("a").netns
        assert not set(other.namespaces) & set(lab.namespaces)


def test_host_names_are_checked(lab: Lab) -> None:
    lab.add_host("R12")
    with pytest.raises(ValueError, match="already exists"):
        lab.add_host("R12")
    for bad in ("", "a/b", "x" * 33, "a b"):
        with pytest.raises(ValueError, match="host name"):
            lab.add_host(bad)


def test_popen_runs_inside_the_host_namespace_with_ipv6_off(lab: Lab) -> None:
    host = lab.add_host("a")
    script = textwrap.dedent("""
        import os
        print(os.stat("/proc/self/ns/net").st_ino)
        print(open("/proc/sys/net/ipv6/conf/eth0/disable_ipv6").read().strip())
        print(open("/proc/sys/net/ipv6/conf/lo/disable_ipv6").read().strip())
    """)
    proc = host.popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    out, _ = proc.communicate(timeout=10)
    assert out.split() == [str(os.stat(NETNS_DIR / host.netns).st_ino), "1", "1"]


def test_frames_cross_the_bridge_and_the_capture_keeps_every_one(lab: Lab, tmp_path: Path) -> None:
    a, b = lab.add_host("a"), lab.add_host("b")
    tx, rx = a.socket(), b.socket()
    frames = [
        goose(GOOSE_GROUP, a.mac, b"untagged"),
        goose(GOOSE_GROUP, a.mac, b"vlan10 prio4", tag=bytes.fromhex("8100800a")),
        goose(GOOSE_GROUP, a.mac, b"vlan0 prio6", tag=bytes.fromhex("8100c000")),
    ] * 50
    with (
        lab.capture(tmp_path / "bridge.pcap") as bridge_cap,
        lab.capture(tmp_path / "port.pcap", host=b) as port_cap,
    ):
        for frame in frames:
            tx.send(frame)
        assert [rx.recv(2.0) for _ in frames] == frames
    for cap in (bridge_cap, port_cap):
        assert cap.stats is not None
        assert cap.stats.captured == cap.stats.received == len(frames)
        assert [p.data for p in read_pcap(cap.path)] == frames  # tcpdump restores tags too


def test_capture_wait_for_sees_packets_while_running(lab: Lab, tmp_path: Path) -> None:
    a, _ = lab.add_host("a"), lab.add_host("b")
    tx = a.socket()
    cap = lab.capture(tmp_path / "live.pcap")
    for n in range(3):
        tx.send(goose(GOOSE_GROUP, a.mac, bytes([n])))
    cap.wait_for(3)
    assert cap.packet_count() == 3
    assert cap.stop().captured == 3
    assert cap.stop().captured == 3  # stopping twice is harmless


def test_a_cpu_mask_is_32_bit_hex_words_highest_first() -> None:
    assert [_cpu_mask(c) for c in (0, 1, 31)] == ["00000001", "00000002", "80000000"]
    assert _cpu_mask(33) == "00000002,00000000"


def test_a_host_forwarded_on_the_last_cpu_keeps_its_frames_in_the_order_it_sent_them(
        lab: Lab) -> None:
    """The grid's condition GOOSE sent before a sample must reach a relay before it: the
    bridge's work moves to one other CPU, one queue, so GOOSE and SV keep their order."""
    pub, sub = lab.add_host("pub"), lab.add_host("sub")
    mask = lab.forward_on_last_cpu(pub)
    if mask is None:
        pytest.skip("this kernel has no RPS")
    shown = subprocess.run(["ip", "netns", "exec", lab.bridge_netns, "cat",
                            f"/sys/class/net/{pub.port}/queues/rx-0/rps_cpus"],
                           capture_output=True, text=True, check=True).stdout
    assert int(shown.replace(",", ""), 16) == 1 << ((os.cpu_count() or 1) - 1)
    tx, rx = pub.socket(), sub.socket()
    frames = [frame for n in range(150) for frame in (
        goose(GOOSE_GROUP, pub.mac, b"%d" % n),
        SV_GROUP + pub.mac + b"\x88\xba" + (b"%d" % n).ljust(46, b"\x00"))]
    for frame in frames:
        tx.send(frame)
    assert [rx.recv(2.0) for _ in frames] == frames


def test_static_multicast_entry_keeps_a_group_to_its_port(lab: Lab) -> None:
    pub, sub, other = lab.add_host("pub"), lab.add_host("sub"), lab.add_host("other")
    tx, rx_sub, rx_other = pub.socket(), sub.socket(), other.socket()
    lab.add_mdb(sub, SV_GROUP.hex("-"))
    for tag in (b"", bytes.fromhex("8100800a")):
        kept = goose(SV_GROUP, pub.mac, b"only for sub", tag)
        flooded = goose(GOOSE_GROUP, pub.mac, b"for everyone", tag)
        tx.send(kept)
        tx.send(flooded)
        assert rx_sub.recv(2.0) == kept
        assert rx_sub.recv(2.0) == flooded
        assert rx_other.recv(2.0) == flooded  # sent after `kept`, which never came
    with pytest.raises(ValueError, match="multicast"):
        lab.add_mdb(sub, pub.mac)


@pytest.mark.usefixtures("lab_tools")
def test_exit_removes_namespaces_processes_and_sockets() -> None:
    with Lab() as lab:
        host = lab.add_host("a")
        proc = host.popen(["sleep", "600"])
        link = host.socket()
        names = set(lab.namespaces)
        assert names <= listed_namespaces()
    assert proc.poll() is not None
    assert not names & listed_namespaces()
    assert lab.namespaces == []
    with pytest.raises(LinkError):
        link.recv(0)  # closed with the lab
    lab.close()  # a second close is harmless


@pytest.mark.usefixtures("lab_tools")
def test_a_ctrl_c_while_the_lab_stops_waits_until_every_namespace_is_gone(
        monkeypatch: pytest.MonkeyPatch) -> None:
    """Pressed again while the first Ctrl-C's clean-up runs: the second one ends the program
    after the clean-up, not inside it."""
    stop = lab_module.stop_process

    def interrupted_stop(proc: subprocess.Popen[bytes]) -> None:
        signal.raise_signal(signal.SIGINT)
        stop(proc)

    monkeypatch.setattr(lab_module, "stop_process", interrupted_stop)
    names: set[str] = set()
    with pytest.raises(KeyboardInterrupt), sigterm_unwinds(), Lab() as lab:
        first, second = lab.add_host("a"), lab.add_host("b")
        procs = [first.popen(["sleep", "600"]), second.popen(["sleep", "600"])]
        names = set(lab.namespaces)
    assert all(proc.poll() is not None for proc in procs)
    assert names and not names & listed_namespaces()


@pytest.mark.usefixtures("lab_tools")
def test_exit_on_an_exception_still_cleans_up() -> None:
    names: set[str] = set()
    with pytest.raises(RuntimeError, match="test failure"), Lab() as lab:
        lab.add_host("a")
        names = set(lab.namespaces)
        raise RuntimeError("test failure")
    assert names and not names & listed_namespaces()


@pytest.mark.usefixtures("lab_tools")
def test_a_forgotten_lab_is_removed_at_interpreter_exit() -> None:
    script = textwrap.dedent("""
        import subprocess
        from ied.fleet.lab import Lab
        lab = Lab()
        lab.add_host("a")
        sleeper = lab.add_host("b").popen(["sleep", "600"], stdout=subprocess.DEVNULL)
        print(sleeper.pid, " ".join(lab.namespaces), flush=True)
        raise SystemExit(3)
    """)
    done = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, timeout=60
    )
    assert done.returncode == 3, done.stderr
    pid, *names = done.stdout.split()
    assert len(names) == 3
    assert not set(names) & listed_namespaces()
    with pytest.raises(ProcessLookupError):
        os.kill(int(pid), 0)


def test_labs_of_killed_processes_are_removed_and_live_ones_kept(lab: Lab) -> None:
    lab.add_host("a")
    script = textwrap.dedent("""
        import os, signal
        from ied.fleet.lab import Lab
        lab = Lab()
        lab.add_host("a")
        print(" ".join(lab.namespaces), flush=True)
        os.kill(os.getpid(), signal.SIGKILL)  # no cleanup of any kind runs
    """)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert done.returncode == -9, done.stderr
    orphans = set(done.stdout.split())
    assert len(orphans) == 2 and orphans <= listed_namespaces()
    assert orphans <= set(remove_stale_labs())
    assert not orphans & listed_namespaces()
    assert set(lab.namespaces) <= listed_namespaces()
