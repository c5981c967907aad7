"""docker-compose.yml and the podman recipe, for real: the compose file validates and says
what issue 5 asks for; a publisher and a subscriber container from the same service template
exchange GOOSE on the internal bridge, seen in the subscriber's log and in a capture of the
bridge, and everything is gone again afterwards.

The first run on a machine installs podman & co. and builds the base image (about a minute);
later runs reuse both, and the project image's layers while the tree is unchanged."""

from __future__ import annotations

import contextlib
import datetime
import json
import os
import pty
import re
import select
import shlex
import shutil
import signal
import subprocess
import sys
import time
import warnings
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml

from ied.fleet import containers
from ied.fleet.containers import COMPOSE_FILE, REPO, Engine, Unavailable
from ied.fleet.lab import wait_until
from ied.fleet.report import wire_view
from ied.link.netns import NETNS_DIR
from ied.link.pcap import PcapError, PcapReader
from ied.runtime.child_output import LineReader, has_event
from ied.scl.loader import load
from ied.simulator.wiring import grid_wiring

pytestmark = pytest.mark.netns

NEIGHBOURHOOD = ("R12", "R21", "R23", "R24", "R25", "R32", "R42", "R52")
GOCBREF = "PROBE/LLN0$GO$gcbProbe"
CHANGES = 5  # state changes the publisher makes
HEARD = 12  # messages the subscriber takes before it exits: fewer than the publisher sends
LAN_FILE = REPO / "docker-compose.lan.yml"
SCD = REPO / "scl" / "microgrid.scd"


def compose_config(binary: Path, env: dict[str, str] | None = None,
                   files: tuple[Path, ...] = (COMPOSE_FILE,)) -> dict[str, Any]:
    """docker-compose.yml (and overrides) as Compose itself resolves it (anchors, merging,
    interpolation, defaults, the profile of .env or of `env`)."""
    argv = [str(binary), *(arg for file in files for arg in ("-f", str(file))), "config",
            "--format", "json"]
    done = subprocess.run(argv, capture_output=True, text=True, check=False,
                          env={**os.environ, **(env or {})}, cwd=REPO)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


@pytest.fixture(scope="module")
def compose_bin() -> Path:
    try:
        return containers.compose_binary()
    except Unavailable as exc:
        pytest.skip(str(exc))


def test_compose_file_matches_the_compose_specification() -> None:
    tool = shutil.which("check-jsonschema")
    if tool is None:
        pytest.skip("check-jsonschema is not installed (test extra: pip install -e '.[test]')")
    done = subprocess.run([tool, "--builtin-schema", "vendor.compose-spec", str(COMPOSE_FILE)],
                          capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stdout + done.stderr


def grid_script(service: dict[str, Any]) -> tuple[list[str], list[str]]:
    """The grid's shell entry: the relays it waits for, and the ied command it then runs."""
    assert service["entrypoint"] == ["sh", "-ec"]
    script = service["command"][0].replace("\\\n", " ")
    waits = re.search(r"^for relay in ([^;]+);", script, re.M)
    runs = re.search(r"^\s*exec ied (.+)$", script, re.M)
    assert waits and runs, script
    return waits.group(1).split(), shlex.split(runs.group(1))


def test_the_committed_compose_file_is_a_fresh_generation(tmp_path: Path) -> None:
    """`ied scl compose` writes docker-compose.yml from the SCD, its LAN override, and the
    .env that makes the whole fleet the default profile."""
    out = tmp_path / "docker-compose.yml"
    done = subprocess.run([sys.executable, "-m", "ied", "scl", "compose", "scl/microgrid.scd",
                           "-o", str(out)], cwd=REPO, capture_output=True, text=True,
                          check=False)
    assert done.returncode == 0, done.stderr
    assert out.read_text() == COMPOSE_FILE.read_text()
    assert (tmp_path / LAN_FILE.name).read_text() == LAN_FILE.read_text()
    assert (tmp_path / ".env").read_text() == (REPO / ".env").read_text()


def test_compose_file_is_the_whole_fleet_from_one_scd(compose_bin: Path) -> None:
    relays = [ied.name for ied in load(REPO / "scl" / "microgrid.scd").ieds
              if ied.type == "relay"]
    assert len(relays) == 40
    fleet = compose_config(compose_bin)  # the .env's default profile
    hood = compose_config(compose_bin, {"COMPOSE_PROFILES": "neighbourhood"})
    for config, grid, members in ((fleet, "grid", relays),
                                  (hood, "grid-neighbourhood", list(NEIGHBOURHOOD))):
        services = config["services"]
        assert set(services) == {grid} | {name.lower() for name in members}
        awaited, grid_command = grid_script(services[grid])
        assert sorted(awaited) == sorted(members)
        for name, service in services.items():
            command = grid_command if name == grid else service["command"]
            assert command[0] == ("grid" if name == grid else "relay"), name
            assert command[command.index("--scl") + 1] == "scl/microgrid.scd", name
            assert command[command.index("--iface") + 1] == "eth0", name
            assert service["init"] is True and {"NET_RAW", "NET_ADMIN"} <= set(
                service["cap_add"])
            assert "network_mode" not in service and list(service["networks"]) == [
                "substation"]
            mounts = {(m["source"], m["target"]) for m in service["volumes"]}
            assert (str(REPO / "scl"), "/opt/ied/scl") in mounts, name
            if name != grid:
                assert command[command.index("--ied") + 1] == name.upper()
        assert grid_command[grid_command.index("--scenario") + 1].startswith(
            "configs/scenarios/")
        assert set(services[grid]["depends_on"]) == {m.lower() for m in members}
        assert config["networks"]["substation"]["internal"] is True


def test_tap_and_lan_override_as_compose_resolves_them(compose_bin: Path) -> None:
    """The `tap` profile is the capture alone, writing into the bind-mounted folder; the LAN
    override makes `substation` a macvlan on $IED_LAN_PARENT and refuses to run without it."""
    tap = compose_config(compose_bin, {"COMPOSE_PROFILES": "tap",
                                       "IED_CAPTURE_DIR": "/srv/pcap"})["services"]
    assert list(tap) == ["tap"]
    command = tap["tap"]["command"]
    assert command[:3] == ["capture", "--iface", "eth0"] and list(tap["tap"]["networks"]) == [
        "substation"]
    written = Path(command[command.index("-w") + 1])
    assert [(m["source"], m["target"]) for m in tap["tap"]["volumes"]] == [
        ("/srv/pcap", str(written.parent))]
    lan = compose_config(compose_bin, {"IED_LAN_PARENT": "eth7"}, (COMPOSE_FILE, LAN_FILE))
    assert lan["networks"]["substation"]["driver"] == "macvlan"
    assert lan["networks"]["substation"]["driver_opts"] == {"parent": "eth7"}
    assert not lan["networks"]["substation"].get("internal")
    unset = subprocess.run([str(compose_bin), "-f", str(COMPOSE_FILE), "-f", str(LAN_FILE),
                            "config"], capture_output=True, text=True, check=False, cwd=REPO,
                           env={k: v for k, v in os.environ.items() if k != "IED_LAN_PARENT"})
    assert unset.returncode != 0 and "IED_LAN_PARENT" in unset.stderr


@pytest.fixture(scope="module")
def engine() -> Iterator[Engine]:
    if os.geteuid() != 0:
        pytest.skip("needs root: podman and a network namespace")
    try:
        containers.compose_binary()
        with containers.engine() as eng:
            yield eng
    except Unavailable as exc:
        pytest.skip(f"containers unavailable here: {exc}")


def probe_compose(path: Path) -> None:
    """docker-compose.yml with its services swapped for a GOOSE publisher and a subscriber
    built from the same template (x-ied) and on the same network, until `ied relay` and
    `ied grid` can run the neighbourhood itself."""
    source = yaml.safe_load(COMPOSE_FILE.read_text())
    template = {k: v for k, v in source["x-ied"].items() if k != "build"}
    iface = ["--iface", "eth0", "--allow-root-namespace"]
    services = {
        "sub": {**template, "command": ["subscribe", *iface, "--json", "--count", str(HEARD),
                                        "--gocbref", GOCBREF]},
        "pub": {**template, "command": ["publish", *iface, "--gocbref", GOCBREF,
                                        "--count", str(CHANGES), "--change-every", "200",
                                        "--min-time", "10", "--max-time", "80",
                                        "--values", "bool:false,int:0", "--vary", "--json"]},
    }
    for service in services.values():  # a literal $ is $$ in a compose file
        service["command"] = [arg.replace("$", "$$") for arg in service["command"]]
    path.write_text(yaml.safe_dump({"services": services, "networks": source["networks"],
                                    "volumes": source["volumes"]}))


def link_names(netns: str | None = None) -> set[str]:
    argv = ["ip", *(["-n", netns] if netns else []), "-j", "link", "show"]
    shown = subprocess.run(argv, capture_output=True, text=True, check=True).stdout
    return {link["ifname"] for link in json.loads(shown)}


def json_lines(text: str) -> list[dict[str, Any]]:
    return [json.loads(line) for line in text.splitlines() if line.startswith("{")]


def test_goose_crosses_the_compose_network(engine: Engine, tmp_path: Path) -> None:
    file = tmp_path / "probe.yml"
    probe_compose(file)
    project = containers.project_name("iedprobe")
    kw: dict[str, Any] = {"file": file, "project_dir": REPO}
    engine.compose(project, "create", **kw)
    capture = engine.capture(project, tmp_path / "probe.pcap")
    engine.compose(project, "start", "sub", **kw)
    engine.wait_for_log(project, "sub", '"listening"', **kw)
    engine.compose(project, "start", "pub", **kw)
    # podman's bridge and the containers' veths are in the engine's namespace, not the root
    assert capture.iface in link_names(engine.netns)
    assert not {n for n in link_names() if n.startswith(("cni-", "veth"))}
    engine.compose(project, "wait", "sub", "pub", check=False, **kw)
    codes = engine.exit_codes(project, **kw)
    logs = {name: engine.compose(project, "logs", "--no-color", "--no-log-prefix", name,
                                 **kw).stdout for name in ("sub", "pub")}
    engine.down(project)
    assert codes == {"sub": 0, "pub": 0}, logs
    heard, said = json_lines(logs["sub"]), json_lines(logs["pub"])
    assert not engine.networks(project), "compose down left the network behind"
    stats = capture.stop()
    assert stats.captured == stats.received

    sent = [f for f in said if f.get("protocol") == "goose"]
    assert len({f["src"] for f in sent}) == 1 and {f["gocbRef"] for f in sent} == {GOCBREF}
    pub_mac = sent[0]["src"]
    accepted = [m for m in heard if m.get("event") == "accepted"]
    assert len(accepted) == HEARD
    assert {m["src"] for m in accepted} == {pub_mac}
    decoded = subprocess.run([sys.executable, "-m", "ied", "decode", "--json", "--strict",
                              str(capture.path)], capture_output=True, text=True, check=False)
    assert decoded.returncode == 0, decoded.stderr
    on_wire = [f for f in json_lines(decoded.stdout)
               if f["protocol"] == "goose" and f["gocbRef"] == GOCBREF]
    assert {f["src"] for f in on_wire} == {pub_mac}
    # The capture ran before the publisher started and the subscriber listened: the bridge
    # carried every frame the publisher sent, and the subscriber heard the first ones, in
    # order.
    def key(frame: dict[str, Any]) -> tuple[int, int, Any]:
        return frame["stNum"], frame["sqNum"], frame["allData"]

    assert [key(f) for f in on_wire] == [key(f) for f in sent]
    assert [key(m) for m in accepted] == [key(f) for f in on_wire[:HEARD]]
    assert sorted({f["stNum"] for f in on_wire}) == list(range(1, CHANGES + 1))
    assert [m["reason"] for m in accepted][:1] == ["first"]


def test_engine_close_takes_everything_down(engine: Engine, tmp_path: Path) -> None:
    """A project left running, from a file of its own with a network of its own name: close()
    removes its containers and network, stops the service and deletes the namespace."""
    file = tmp_path / "idle.yml"
    idle = {"image": containers.IMAGE, "init": True, "networks": ["other"],
            "command": ["subscribe", "--iface", "eth0", "--allow-root-namespace", "--json"]}
    file.write_text(yaml.safe_dump({"services": {"idle": idle},
                                    "networks": {"other": {"internal": True}}}))
    project = containers.project_name("iedidle")
    kw: dict[str, Any] = {"file": file, "project_dir": tmp_path}
    workdir = tmp_path / "engine"
    workdir.mkdir()
    with Engine(workdir, containers.engine_env(workdir)) as eng:
        eng.compose(project, "up", "--detach", **kw)
        eng.wait_for_log(project, "idle", '"listening"', **kw)
        assert eng.exit_codes(project, **kw) == {"idle": None}  # still running
        (network,) = eng.networks(project)
        assert eng._service is not None
        service = Path(f"/proc/{eng._service.pid}")
        netns = NETNS_DIR / eng.netns
        assert netns.exists() and service.exists() and eng.socket.is_socket()
    label = f"label=com.docker.compose.project={project}"
    left = subprocess.run(["podman", "ps", "-aq", "--filter", label], capture_output=True,
                          text=True, check=True, env=engine.env).stdout
    nets = subprocess.run(["podman", "network", "ls", "-q"], capture_output=True, text=True,
                          check=True, env=engine.env).stdout.split()
    assert not left and network not in nets
    assert not netns.exists() and not service.exists()
    assert not (containers.CNI_LEASES / network).exists()


def test_whole_fleet_clears_the_l12_fault(engine: Engine, tmp_path: Path) -> None:
    """`docker compose up` of docker-compose.yml itself, on its default profile (the grid
    and all 40 relays) and scenario (pole-pole fault on L12): R12 and R21 trip by rule 1,
    no other relay does, the grid opens exactly their breakers, and their trip GOOSE is in a
    capture of the bridge."""
    if not (REPO / "configs" / "settings.yaml").exists():
        pytest.skip("the relays need configs/settings.yaml (`ied settings derive`)")
    project = containers.project_name("iedfleet")
    relays = [ied.name.lower() for ied in load(REPO / "scl" / "microgrid.scd").ieds
              if ied.type == "relay"]
    engine.compose(project, "create", timeout=600)  # the capture runs before the first frame
    capture = engine.capture(project, tmp_path / "fleet.pcap")
    started = time.monotonic()
    up = engine.compose(project, "up", "--abort-on-container-exit", "--exit-code-from", "grid",
                        check=False, timeout=900)
    took = time.monotonic() - started
    returned = datetime.datetime.now(datetime.UTC).isoformat()
    state = engine.podman("inspect", "--format", "{{json .State}}", f"{project}-grid-1",
                          check=False)
    died, events = engine.deaths(project, "grid")
    text = {svc: engine.compose(project, "logs", "--no-color", "--no-log-prefix", svc).stdout
            for svc in ("grid", *relays)}
    engine.down(project)
    capture.stop()

    # The grid's exit status is the engine's record of its run: the exit code of the
    # container's first `died` event. compose's own --exit-code-from is compared with it:
    # compose 2.22 (PyPI's last wheel) behind podman 4.3 has returned 2 after a grid log
    # that ended cleanly, about once in six CI runs, and after some runs every container is
    # attached to again once it exited, which podman's Docker API answers by initialising
    # it anew (its state `initialized`, a second `died` with code 2 when it is taken down).
    # Either shows compose's words, the container's state and its events.
    said = [line for line in up.stderr.splitlines()
            if not re.match(r"\s*Container \S+\s+Stopp", line)]
    why = "\n".join((text["grid"][-1500:], *said[-40:], up.stdout[-1500:],
                     f"compose up returned {up.returncode} at {returned}; the grid's state: "
                     f"{state.stdout}"
                     f"{state.stderr}; its events:", events))
    assert died[:1] == [0], why
    if up.returncode != 0:
        warnings.warn(why, stacklevel=1)
    print(f"whole fleet in containers: up to the grid's stop in {took:.0f} s")
    logs = {svc: json_lines(out) for svc, out in text.items()}
    tripped = {r.upper(): next(x["rule"] for x in logs[r] if x.get("decision") == "Trip")
               for r in relays if any(x.get("decision") == "Trip" for x in logs[r])}
    assert tripped == {"R12": 1, "R21": 1}
    stopped = [x for x in logs["grid"] if x.get("event") == "grid stopped"]
    assert [sorted(x["breakers_open"]) for x in stopped] == [["R12", "R21"]]
    decoded = subprocess.run([sys.executable, "-m", "ied", "decode", "--strict",
                              str(capture.path)], capture_output=True, text=True, check=False)
    assert decoded.returncode == 0, decoded.stderr
    wiring = grid_wiring(load(REPO / "scl" / "microgrid.scd"), "GRID")
    view = wire_view(capture.path, wiring, NEIGHBOURHOOD)
    assert set(view.first_trip_frame) == {"R12", "R21"}


def pcap_so_far(path: Path) -> list[bytes]:
    """The frames of a capture still being written (its tail may be mid-record)."""
    frames: list[bytes] = []
    try:
        with PcapReader(path) as reader:
            frames.extend(packet.data for packet in reader)
    except (PcapError, FileNotFoundError):
        pass
    return frames


def test_lan_override_and_tap_open_the_fleet_to_outside_tools(
        engine: Engine, compose_bin: Path, tmp_path: Path) -> None:
    """docker-compose.lan.yml with a veth in the engine's namespace as the host NIC: a test
    set on the veth's peer hears R12's and R21's GOOSE from their containers, named by the
    SCD, and what it publishes reaches the containers' LAN; the `tap` service has both in
    its pcap, which `ied decode --strict` and tshark read. Nothing is in the root namespace."""
    parent, wire, ns = "lanparent", "lantestset", engine.netns
    for args in (["add", parent, "type", "veth", "peer", "name", wire],
                 ["set", parent, "up"], ["set", wire, "up"]):
        subprocess.run(["ip", "-n", ns, "link", *args], check=True)
    captures = tmp_path / "captures"
    captures.mkdir()
    config = compose_config(compose_bin, {"IED_LAN_PARENT": parent, "COMPOSE_PROFILES": "fleet,tap",
                                          "IED_CAPTURE_DIR": str(captures)},
                            (COMPOSE_FILE, LAN_FILE))
    file = tmp_path / "lan.json"  # the merged file: the engine takes one
    file.write_text(json.dumps(config))
    project = containers.project_name("iedlan")
    kw: dict[str, Any] = {"file": file, "project_dir": REPO}
    ied = [sys.executable, "-m", "ied"]
    try:
        test_sets = {
            name: engine.lab.popen(ns, [*ied, "subscribe", "--iface", wire, "--scl", str(SCD),
                                        "--gocbref", f"{name}PROT/LLN0$GO$gcbStatus",
                                        "--json", "--count", "1"],
                                   cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                   text=True)
            for name in ("R12", "R21")}
        engine.compose(project, "create", "tap", "r12", "r21", **kw)
        for name, proc in test_sets.items():
            LineReader(proc.stderr, f"test set {name}", proc).expect(has_event("listening"),
                                                                     60)
        engine.compose(project, "start", "tap", **kw)
        engine.wait_for_log(project, "tap", '"listening"', **kw)
        assert parent not in link_names() and wire not in link_names()
        publisher = engine.lab.popen(ns, [*ied, "publish", "--iface", wire, "--gocbref", GOCBREF,
                                          "--count", "1", "--change-every", "100", "--json"],
                                     cwd=REPO, stdout=subprocess.PIPE, text=True)
        engine.compose(project, "start", "r12", "r21", **kw)
        said, _ = publisher.communicate(timeout=60)
        assert publisher.returncode == 0
        heard = {name: proc.communicate(timeout=60) for name, proc in test_sets.items()}
        test_set_mac = next(f["src"] for f in json_lines(said) if f.get("protocol") == "goose")
        pcap = captures / "substation.pcap"
        wait_until(lambda: any(bytes.fromhex(test_set_mac.replace(":", "")) == frame[6:12]
                               for frame in pcap_so_far(pcap)),
                   "the test set's frame in the tap's capture", 30)
        engine.compose(project, "stop", "tap", **kw)
        codes = engine.exit_codes(project, **kw)
    finally:
        engine.down(project)
        subprocess.run(["ip", "-n", ns, "link", "del", parent], check=False)

    assert codes["tap"] == 0
    for name, (out, err) in heard.items():
        (record,) = json_lines(out)
        assert record["event"] == "accepted", err
        assert record["gocbRef"] == f"{name}PROT/LLN0$GO$gcbStatus"
        assert record["scl"]["mismatch"] == [] and record["src"] != test_set_mac
        assert record["allData"][0]["ref"] == f"{name}PROT/PTOC1.Str.general"
    decoded = subprocess.run([*ied, "decode", "--json", "--strict", "--scl", str(SCD),
                              str(pcap)], cwd=REPO, capture_output=True, text=True, check=False)
    assert decoded.returncode == 0, decoded.stderr
    goose = [f for f in json_lines(decoded.stdout) if f["protocol"] == "goose"]
    assert {f["gocbRef"] for f in goose} == {"R12PROT/LLN0$GO$gcbStatus",
                                             "R21PROT/LLN0$GO$gcbStatus", GOCBREF}
    assert {f["vlan_id"] for f in goose if f["gocbRef"] != GOCBREF} == {10}  # tags kept
    tshark = shutil.which("tshark")
    if tshark is not None:
        shown = subprocess.run([tshark, "-r", str(pcap), "-Y", "goose", "-T", "fields",
                                "-e", "goose.gocbRef"], capture_output=True, text=True,
                               check=True)
        assert shown.stdout.split() == [f["gocbRef"] for f in goose]


def _processes_naming(text: str) -> dict[int, str]:
    """The live processes whose command line contains `text`: pid -> command line."""
    found = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                argv = (entry / "cmdline").read_bytes().split(b"\0")
            except OSError:  # gone meanwhile
                continue
            line = " ".join(a.decode(errors="replace") for a in argv if a)
            if text in line:
                found[int(entry.name)] = line
    return found


UP = ["--", "--profile", "neighbourhood", "up"]  # `ied containers` of the neighbourhood


def assert_taken_down(engine: Engine, project: str, pid: int, said: str) -> None:
    """No container of the project, no process naming it (compose, podman's conmons), and
    no namespace left of the labs process `pid` made (ied.fleet.lab names them by pid)."""
    label = f"label=com.docker.compose.project={project}"
    left = subprocess.run(["podman", "ps", "-aq", "--filter", label], capture_output=True,
                          text=True, check=True, env=engine.env).stdout.split()
    assert left == [], said
    assert _processes_naming(project) == {}, said
    labs = [n.name for n in NETNS_DIR.glob(f"*-{pid}-*")] if NETNS_DIR.is_dir() else []
    assert labs == [], said


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT])
def test_ied_containers_stopped_by_a_signal_takes_everything_down(
        engine: Engine, signum: int) -> None:
    """`ied containers` with no terminal, sent SIGTERM (or SIGINT, as `kill -INT` sends it:
    to it alone) once the grid runs: it tells compose to stop, once, as Ctrl-C would, then
    takes the rest down (the project's containers, compose itself, its podman service and
    lab namespace), and exits 128 + the signal."""
    project = containers.project_name("iedterm")
    proc = subprocess.Popen([sys.executable, "-m", "ied", "containers", "--project", project,
                             *UP], cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            start_new_session=True)
    assert proc.stdout is not None
    try:
        LineReader(proc.stdout, "ied containers", proc).expect(
            lambda line: '"grid running"' in line, 600)
    finally:
        proc.send_signal(signum)
        try:
            said, _ = proc.communicate(timeout=containers.COMPOSE_TIMEOUT + 180)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            raise
    text = said.decode(errors="replace")
    tail = text[-3000:]
    assert proc.returncode == 128 + signum, tail
    assert "Gracefully stopping" in text, tail  # compose's own stop, as on Ctrl-C
    assert_taken_down(engine, project, proc.pid, tail)


class Shell:
    """An interactive bash on a pseudo-terminal of its own, with job control, as a user
    types into one. Everything written there is kept in `said`."""

    def __init__(self) -> None:
        pid, self.fd = pty.fork()
        if pid == 0:  # the child: the pseudo-terminal is its controlling terminal
            try:
                os.chdir(REPO)
                os.execve("/bin/bash", ["bash", "--norc", "--noprofile", "-i"],
                          {**os.environ, "PS1": "$ ", "TERM": "dumb"})
            finally:
                os._exit(127)
        self.pid = pid
        self.said = b""

    def read_until(self, wanted: re.Pattern[bytes] | None, timeout: float) -> bool:
        """Read until `wanted` matches what was written (None: never), the shell closed
        the terminal, or `timeout` s."""
        deadline = time.monotonic() + timeout
        while wanted is None or not wanted.search(self.said):
            if time.monotonic() > deadline:
                return False
            ready, _, _ = select.select([self.fd], [], [], 0.05)
            if ready:
                try:
                    chunk = os.read(self.fd, 65536)
                except OSError:  # EIO: the shell has ended
                    chunk = b""
                if not chunk:
                    return wanted is not None and bool(wanted.search(self.said))
                self.said += chunk
        return True

    def type(self, keys: bytes) -> None:
        os.write(self.fd, keys)

    def in_foreground(self, pid: int, timeout: float) -> bool:
        """Whether the process group of `pid` is (within `timeout` s) the terminal's
        foreground one, which a key typed now reaches."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            with contextlib.suppress(OSError):
                if os.tcgetpgrp(self.fd) == os.getpgid(pid):
                    return True
            self.read_until(None, 0.05)  # keep reading: a full terminal blocks the job
        return False

    def close(self, job: int) -> None:
        """The job's `ied containers` (pid `job`, 0: none) stopped first, as SIGTERM stops
        it, its clean-up run (a job the shell's end hung up would leave everything
        behind); then the shell ends, SIGKILL if it will not."""
        try:
            if job > 0 and Path(f"/proc/{job}").exists():
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(os.getpgid(job), signal.SIGCONT)  # stopped by Ctrl-Z
                    os.kill(job, signal.SIGTERM)
                deadline = time.monotonic() + containers.COMPOSE_TIMEOUT + 60
                while Path(f"/proc/{job}").exists() and time.monotonic() < deadline:
                    self.read_until(None, 0.1)
        finally:
            with contextlib.suppress(OSError):
                self.type(b"exit\n")
            self.read_until(None, 10)
            ended, _ = os.waitpid(self.pid, os.WNOHANG)
            if not ended:
                os.kill(self.pid, signal.SIGKILL)
                os.waitpid(self.pid, 0)
            os.close(self.fd)

    def text(self) -> str:
        return self.said.decode(errors="replace")[-3000:]


def containers_job(shell: Shell, project: str) -> tuple[int, bool]:
    """`ied containers` of the neighbourhood typed at the shell's prompt, its exit code
    echoed after it as EXIT=N: its pid (0 if it did not start) and whether the grid runs
    with the job in the terminal's foreground, where a typed key reaches it."""
    assert shell.read_until(re.compile(rb"\$ "), 30), shell.text()
    shell.type(f"{sys.executable} -m ied containers --project {project} {' '.join(UP)}; "
               "echo EXIT=$?\n".encode())
    pid, deadline = 0, time.monotonic() + 30
    while not pid and time.monotonic() < deadline:
        pid = next((p for p, line in _processes_naming(project).items()
                    if f"ied containers --project {project}" in line), 0)
        shell.read_until(None, 0.05)
    return pid, (pid > 0 and shell.read_until(re.compile(rb'"grid running"'), 600)
                 and shell.in_foreground(pid, 30))


def interrupted(shell: Shell, label: str) -> bool:
    """Ctrl-C typed into the shell, then whether the job's exit code, echoed as label=N
    after it, came within the time compose has to stop (and be killed)."""
    shell.type(b"\x03")  # ^C
    # a digit: the typed line's own echo has "label=$?"
    return shell.read_until(re.compile(rb"%s=\d+" % label.encode()),
                            containers.COMPOSE_TIMEOUT + 180)


def echoed(text: str, label: str) -> str | None:
    """The exit code the shell echoed as label=N, if it did."""
    found = re.search(rf"{label}=(\d+)", text)
    return found[1] if found else None


def test_ied_containers_in_a_shell_stops_on_ctrl_c(engine: Engine) -> None:
    """Ctrl-C typed into the shell reaches the job, compose with it, once: compose stops
    its containers, and `ied containers` takes the rest down and exits 130."""
    project = containers.project_name("iedctrlc")
    shell, pid = Shell(), 0
    try:
        pid, running = containers_job(shell, project)
        ended = running and interrupted(shell, "EXIT")
    finally:
        shell.close(pid)
    text = shell.said.decode(errors="replace")
    assert running and ended, shell.text()
    assert echoed(text, "EXIT") == "130", shell.text()
    assert "Gracefully stopping" in text, shell.text()  # compose's own stop
    assert_taken_down(engine, project, pid, shell.text())


def test_ied_containers_in_a_shell_stops_with_ctrl_z_and_goes_on_with_fg(
        engine: Engine) -> None:
    """Ctrl-Z stops the whole job, compose with it, as the shell shows; `fg` lets both go
    on, and a Ctrl-C then still ends the run whole."""
    project = containers.project_name("iedctrlz")
    shell, pid = Shell(), 0
    try:
        pid, running = containers_job(shell, project)
        if running:
            shell.type(b"\x1a")  # ^Z
        # stopped, the shell goes on with the line: its echo says so (128 + SIGTSTP)
        stopped = running and shell.read_until(
            re.compile(b"EXIT=%d" % (128 + signal.SIGTSTP)), 30)
        if stopped:
            shell.type(b"fg; echo FG_EXIT=$?\n")
        again = stopped and shell.in_foreground(pid, 30)
        ended = again and interrupted(shell, "FG_EXIT")
    finally:
        shell.close(pid)
    text = shell.said.decode(errors="replace")
    assert running and stopped and again and ended, shell.text()
    assert "Stopped" in text, shell.text()
    assert echoed(text, "FG_EXIT") == "130", shell.text()
    assert_taken_down(engine, project, pid, shell.text())
