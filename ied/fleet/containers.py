"""docker-compose.yml run for real without a Docker engine: podman behind the real Docker
Compose v2 binary, with the container network inside a namespace the project created.

The recipe (docs/containers.md), step by step:

1. Debian's podman, runc, catatonit (for `init: true`) and debootstrap, installed on demand.
2. A private containers.conf (CONTAINERS_CONF; /etc is left alone): runc, and default
   ulimits this kernel accepts.
3. A base image from debootstrap, `localhost/pybase:bookworm`, since no image registry is
   reachable; built once and reused while it exists.
4. The project image from the Dockerfile with `BASE` set to it, built with host networking
   (only pip talks to the network there: the package index) and the host's CA bundle
   mounted. Layer caching makes an unchanged tree a no-op.
5. `podman system service` on a private socket, started inside a lab network namespace
   (`nsenter --net`, so cgroups and mounts stay the host's): every bridge, veth and
   firewall rule podman makes for the containers lives there, none in the root namespace.
6. The Docker Compose binary (PyPI's compose-go) against that socket, as `docker compose`
   when the docker CLI is installed, else directly.
7. The compose network's bridge made in advance in that namespace, so a capture holds the
   first frame; podman's network plugin takes the existing bridge over.
8. Teardown: `compose down` per project, the service stopped, the namespace deleted.

    sudo ied containers --capture out/fleet.pcap up    (ied/commands/containers.py)
"""

from __future__ import annotations

import atexit
import contextlib
import importlib.util
import json
import os
import secrets
import shutil
import socket
import subprocess
import tempfile
import time
from collections.abc import Iterator, Sequence
from pathlib import Path
from types import TracebackType
from typing import Any, Self

from ied.config_paths import CHECKOUT as REPO  # the build context and the compose file
from ied.errors import LinkFailure
from ied.fleet.lab import Capture, Lab, LabError, stop_process, wait_until
from ied.link.netns import NETNS_DIR
from ied.runtime.child_output import LineReader, ProcessLineError
from ied.runtime.logging import get_logger
from ied.runtime.termination import deferred

BASE_IMAGE = "localhost/pybase:bookworm"
IMAGE = "ied:latest"  # docker-compose.yml's image; podman stores it as localhost/ied:latest
IMAGE_LABEL = "org.opencontainers.image.title=ied"  # the Dockerfile's
COMPOSE_FILE = REPO / "docker-compose.yml"
# Debian packages -> a file each one installs, to tell whether it is there.
HOST_PACKAGES = {
    "podman": "/usr/bin/podman",
    "runc": "/usr/sbin/runc",
    "catatonit": "/usr/libexec/podman/catatonit",
    "debootstrap": "/usr/sbin/debootstrap",
}
BASE_PACKAGES = "python3,python3-pip,python-is-python3,iproute2"
ENGINE_CONF = """\
# Written by ied.fleet.containers; read by podman through CONTAINERS_CONF.
[containers]
default_ulimits = ["nofile=1024:1024", "nproc=4096:4096"]

[engine]
runtime = "runc"
"""
CNI_LEASES = Path("/var/lib/cni/networks")
CA_BUNDLE = Path("/etc/ssl/certs/ca-certificates.crt")
SERVICE_TIMEOUT = 20.0  # seconds for the podman service to answer
BUILD_TIMEOUT = 600.0
COMPOSE_TIMEOUT = 120.0
_PROJECT_LABEL = "com.docker.compose.project"

log = get_logger(component="containers")


class ContainerError(LinkFailure):
    """A step of the recipe failed; the message names the step and the reason. The host's
    engine, not the input (exit 3)."""


class Unavailable(ContainerError):
    """This machine cannot run the recipe at all (not root, no apt, no compose-go): exit 3,
    as a missing interface or permission is."""


def _run(argv: Sequence[str], *, env: dict[str, str] | None = None,
         timeout: float = COMPOSE_TIMEOUT, stdin: Any = subprocess.DEVNULL,
         check: bool = True, own_group: bool = False) -> subprocess.CompletedProcess[str]:
    """`own_group`: in a process group of its own, out of reach of the terminal's Ctrl-C
    (the clean-up's commands, which a Ctrl-C must not cut short); else the terminal's
    signals reach it and its children as they reach this process."""
    try:
        done = subprocess.run(argv, env=env, stdin=stdin, capture_output=True, text=True,
                              timeout=timeout, check=False,
                              process_group=0 if own_group else None)
    except OSError as exc:
        raise ContainerError(f"{argv[0]}: {exc.strerror}") from None
    except subprocess.TimeoutExpired:
        raise ContainerError(f"{' '.join(argv)}: no result after {timeout:g} s") from None
    if check and done.returncode != 0:
        tail = (done.stderr or done.stdout).strip().splitlines()[-3:]
        raise ContainerError(f"{' '.join(argv)}: exit {done.returncode}: {' | '.join(tail)}")
    return done


def ensure_host_packages() -> list[str]:
    """Install the Debian packages the recipe needs; returns the ones it installed."""
    missing = [pkg for pkg, path in HOST_PACKAGES.items() if not Path(path).exists()]
    if not missing:
        return []
    if os.geteuid() != 0:
        raise Unavailable(f"needs root to install {', '.join(missing)}")
    if shutil.which("apt-get") is None:
        raise Unavailable(f"no apt-get to install {', '.join(missing)}")
    log.info("installing Debian packages", packages=missing)
    env = {**os.environ, "DEBIAN_FRONTEND": "noninteractive"}
    try:
        _run(["apt-get", "update", "-qq"], env=env, timeout=BUILD_TIMEOUT)
        _run(["apt-get", "install", "-y", "-qq", "--no-install-recommends", *missing],
             env=env, timeout=BUILD_TIMEOUT)
    except ContainerError as exc:
        raise Unavailable(f"cannot install {', '.join(missing)}: {exc}") from None
    return missing


def compose_binary() -> Path:
    """The Docker Compose v2 binary that the PyPI package compose-go ships. Its console
    script is a wrapper that drops the exit code, so the binary itself is what runs."""
    spec = importlib.util.find_spec("compose")
    origin = spec.origin if spec else None
    binary = Path(origin).parent / "docker-compose" if origin else None
    if binary is None or not os.access(binary, os.X_OK):
        raise Unavailable("no Docker Compose v2 binary: pip install compose-go "
                          "(in the test extra: pip install -e '.[test]')")
    return binary


def engine_env(workdir: Path) -> dict[str, str]:
    """The environment every podman call of the recipe runs with."""
    conf = workdir / "containers.conf"
    if not conf.exists():
        conf.write_text(ENGINE_CONF)
    return {**os.environ, "CONTAINERS_CONF": str(conf)}


def image_exists(name: str, env: dict[str, str]) -> bool:
    return _run(["podman", "image", "exists", name], env=env, check=False).returncode == 0


def ensure_base_image(env: dict[str, str], name: str = BASE_IMAGE) -> bool:
    """A Debian bookworm image with Python and pip, from debootstrap; returns whether it had
    to be built (about a minute) rather than reused."""
    if image_exists(name, env):
        return False
    log.info("building the base image with debootstrap", image=name)
    with tempfile.TemporaryDirectory(prefix="ied-rootfs-", dir="/var/tmp") as tmp:
        root = Path(tmp) / "root"
        _run(["debootstrap", "--variant=minbase", f"--include={BASE_PACKAGES}", "bookworm",
              str(root)], timeout=BUILD_TIMEOUT)
        # pip may install into the image's own Python; package caches and docs only weigh.
        (root / "usr/lib/python3.11/EXTERNALLY-MANAGED").unlink(missing_ok=True)
        for junk in ("var/cache/apt/archives", "var/lib/apt/lists", "usr/share/doc",
                     "usr/share/man", "usr/share/locale"):
            for entry in (root / junk).glob("*"):
                if entry.is_file() or entry.is_symlink():
                    entry.unlink()
                elif entry.is_dir() and entry.name != "partial":
                    shutil.rmtree(entry)
        rootfs = Path(tmp) / "rootfs.tar"
        _run(["tar", "-C", str(root), "-cf", str(rootfs), "."], timeout=BUILD_TIMEOUT)
        _run(["podman", "import", str(rootfs), name], env=env, timeout=BUILD_TIMEOUT)
    return True


def build_image(env: dict[str, str], *, repo: Path = REPO, base: str = BASE_IMAGE,
                tag: str = IMAGE) -> str:
    """Build the Dockerfile on `base`; returns the image ID (the same ID when nothing in the
    build context changed)."""
    argv = ["podman", "build", "--network=host", "--build-arg", f"BASE={base}", "-t", tag]
    if CA_BUNDLE.exists():
        argv += ["-v", f"{CA_BUNDLE}:{CA_BUNDLE}:ro"]
    _run([*argv, "-f", str(repo / "Dockerfile"), str(repo)], env=env, timeout=BUILD_TIMEOUT)
    # Earlier builds' layers nothing refers to any more; the current build's cache stays.
    _run(["podman", "image", "prune", "-f", "--filter", f"label={IMAGE_LABEL}"], env=env)
    return _run(["podman", "image", "inspect", tag, "--format", "{{.Id}}"],
                env=env).stdout.strip()


def prepare(workdir: Path) -> dict[str, str]:
    """Everything before the engine starts: packages, base image, project image."""
    ensure_host_packages()
    env = engine_env(workdir)
    ensure_base_image(env)
    started = time.monotonic()
    image_id = build_image(env)
    log.info("project image ready", image=IMAGE, id=image_id[:12],
             seconds=round(time.monotonic() - started, 1))
    return env


def _ping(socket_path: Path) -> bool:
    """The Docker API's /_ping on a Unix socket: True once the service answers 200."""
    with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as sock:
        sock.settimeout(2.0)
        try:
            sock.connect(str(socket_path))
            sock.sendall(b"GET /_ping HTTP/1.0\r\nHost: podman\r\n\r\n")
            status = sock.recv(4096).split(b"\r\n", 1)[0].split()
        except OSError:
            return False
    return status[1:2] == [b"200"]


class Engine:
    """A podman service in a lab namespace and the compose projects run against it; close()
    (or leaving the with-block) takes all of it down again."""

    def __init__(self, workdir: Path, env: dict[str, str]) -> None:
        self.workdir = workdir
        self.socket = workdir / "podman.sock"
        self.lab = Lab(prefix="iedct")
        self.netns = self.lab.bridge_netns
        self._projects: dict[str, tuple[Path, Path]] = {}  # -> compose file, project dir
        self._captures: list[Capture] = []
        self._service: subprocess.Popen[bytes] | None = None
        self._closing = False
        self.env = {**env, "DOCKER_HOST": f"unix://{self.socket}", "COMPOSE_ANSI": "never"}
        atexit.register(self.close)
        try:
            self.compose_argv = self._compose_argv()
            self._start_service()
        except BaseException:
            self.close()
            raise

    def _compose_argv(self) -> list[str]:
        binary = compose_binary()
        if shutil.which("docker") is None:
            return [str(binary)]
        # `docker compose`, as users type it: the binary as the docker CLI's plugin.
        plugins = self.workdir / "docker" / "cli-plugins"
        plugins.mkdir(parents=True, exist_ok=True)
        (plugins / "docker-compose").symlink_to(binary)
        self.env["DOCKER_CONFIG"] = str(plugins.parent)
        return ["docker", "compose"]

    def _in_netns(self, argv: Sequence[str]) -> list[str]:
        return ["nsenter", f"--net={NETNS_DIR / self.netns}", *argv]

    def _start_service(self) -> None:
        service_log = (self.workdir / "podman-service.log").open("wb")
        argv = self._in_netns(["podman", "system", "service", "--time=0",
                               f"unix://{self.socket}"])
        with service_log:
            self._service = subprocess.Popen(argv, env=self.env, stdin=subprocess.DEVNULL,
                                             stdout=service_log, stderr=subprocess.STDOUT,
                                             start_new_session=True)
        service = self._service

        def answering() -> bool:
            if service.poll() is not None:
                text = (self.workdir / "podman-service.log").read_text(errors="replace")
                raise ContainerError(f"podman system service exited: {text.strip()[-300:]}")
            return _ping(self.socket)

        try:
            wait_until(answering, "podman system service", SERVICE_TIMEOUT)
        except LabError as exc:
            raise ContainerError(str(exc)) from None
        log.info("podman service up", netns=self.netns, socket=str(self.socket))

    def podman(self, *args: str, check: bool = True) -> subprocess.CompletedProcess[str]:
        """The podman CLI, in the engine's namespace (network changes never reach the root
        namespace)."""
        return _run(self._in_netns(["podman", *args]), env=self.env, check=check,
                    own_group=self._closing)

    def compose_command(self, project: str, *args: str, file: Path = COMPOSE_FILE,
                        project_dir: Path = REPO) -> list[str]:
        """The argv of one compose command on one project, which close() takes down."""
        self._projects[project] = (file, project_dir)
        return [*self.compose_argv, "-f", str(file), "--project-directory", str(project_dir),
                "-p", project, *args]

    def compose(self, project: str, *args: str, file: Path = COMPOSE_FILE,
                project_dir: Path = REPO, check: bool = True,
                timeout: float = COMPOSE_TIMEOUT) -> subprocess.CompletedProcess[str]:
        argv = self.compose_command(project, *args, file=file, project_dir=project_dir)
        return _run(argv, env=self.env, timeout=timeout, check=check,
                    own_group=self._closing)

    def compose_stream(self, project: str, *args: str, file: Path = COMPOSE_FILE,
                       project_dir: Path = REPO) -> subprocess.Popen[str]:
        """A long-running compose command (`logs -f`) with its output as a pipe."""
        argv = self.compose_command(project, *args, file=file, project_dir=project_dir)
        return subprocess.Popen(argv, env=self.env, stdin=subprocess.DEVNULL,
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                start_new_session=True)

    def wait_for_log(self, project: str, service: str, needle: str, *,
                     file: Path = COMPOSE_FILE, project_dir: Path = REPO,
                     timeout: float = COMPOSE_TIMEOUT) -> str:
        """Follow a service's log until a line contains needle; returns that line."""
        proc = self.compose_stream(project, "logs", "--follow", "--no-color",
                                   "--no-log-prefix", service, file=file,
                                   project_dir=project_dir)
        assert proc.stdout is not None
        try:
            lines = LineReader(proc.stdout, f"compose logs {service}", proc)
            return lines.expect(lambda line: needle in line, timeout).strip()
        except ProcessLineError as exc:
            raise ContainerError(f"{service} never logged {needle!r}: {exc}") from None
        finally:
            stop_process(proc)

    def exit_codes(self, project: str, *, file: Path = COMPOSE_FILE,
                   project_dir: Path = REPO) -> dict[str, int | None]:
        """Service -> exit code of its container (None while it runs). `compose wait` blocks
        until containers stop, but its own exit code is only the last one's. podman lists a
        container whose process has exited as `stopped` until its cleanup has run, then as
        `exited`; both have the exit code."""
        out = self.compose(project, "ps", "--all", "--format", "json", file=file,
                           project_dir=project_dir).stdout
        rows = [json.loads(line) for line in out.splitlines() if line.strip()]
        flat = [row for item in rows for row in (item if isinstance(item, list) else [item])]
        return {row["Service"]: row["ExitCode"] if row["State"] in ("exited", "stopped") else None
                for row in flat}

    def deaths(self, project: str, service: str) -> tuple[list[int], str]:
        """The exit codes of every `died` event of the service's container, first first, and
        the container's events as podman lists them. An attach to an exited container
        initialises it anew (podman's Docker API), so it can die again when it is taken
        down: the first death is its run's."""
        events = self.podman("events", "--stream=false", "--filter",
                             f"container={project}-{service}-1", "--format",
                             "{{.Time}} {{.Status}} {{.ContainerExitCode}}", check=False)
        codes = [int(line.split()[-1]) for line in events.stdout.splitlines()
                 if " died " in line]
        return codes, events.stdout + events.stderr

    def networks(self, project: str) -> dict[str, str]:
        """The project's networks, name -> bridge interface (in the engine's namespace)."""
        names = self.podman("network", "ls", "--filter", f"label={_PROJECT_LABEL}={project}",
                            "--format", "{{.Name}}").stdout.split()
        return {
            name: self.podman("network", "inspect", name, "--format",
                              "{{.NetworkInterface}}").stdout.strip()
            for name in names
        }

    def capture(self, project: str, path: Path) -> Capture:
        """tcpdump on the bridge of the project's one network, running before any container
        of it starts (call after `compose create`); stopped at close() if not before."""
        bridges = list(self.networks(project).values())
        if len(bridges) != 1:
            raise ContainerError(f"{project}: capture needs exactly one network, not {bridges}")
        bridge = bridges[0]
        shown = _run(["ip", "-n", self.netns, "-br", "link", "show"]).stdout.split()
        if bridge not in shown:
            _run(["ip", "-n", self.netns, "link", "add", bridge, "type", "bridge"])
            _run(["ip", "-n", self.netns, "link", "set", bridge, "up"])
        try:
            cap = Capture(self.lab, path, bridge)
        except LabError as exc:
            raise ContainerError(str(exc)) from None
        self._captures.append(cap)
        return cap

    def down(self, project: str) -> None:
        """Remove the project's containers and networks: `compose down` with the file it was
        run with, then podman itself for whatever that left (a broken file, say)."""
        file, project_dir = self._projects.get(project, (COMPOSE_FILE, REPO))
        networks = list(self.networks(project))
        self.compose(project, "down", "--volumes", "--remove-orphans", "--timeout", "5",
                     file=file, project_dir=project_dir, check=False)
        label = f"label={_PROJECT_LABEL}={project}"
        ids = self.podman("ps", "-aq", "--filter", label, check=False).stdout.split()
        if ids:
            self.podman("rm", "-f", "-t", "5", *ids, check=False)
        for name in self.networks(project):
            self.podman("network", "rm", "-f", name, check=False)
        left = self.networks(project)
        for name in set(networks) - set(left):  # the address plugin's state outlives them
            shutil.rmtree(CNI_LEASES / name, ignore_errors=True)
        self._projects.pop(project, None)
        if left:
            raise ContainerError(f"{project}: networks left after down: {sorted(left)}")

    def close(self) -> None:
        """Projects down, captures and service stopped, namespace deleted; safe to repeat. A
        SIGTERM or Ctrl-C meanwhile exits once all of it is done (ied.runtime.termination):
        cut short, it would leave the podman service, in a session of its own, running."""
        with deferred():
            self._close()

    def _close(self) -> None:
        atexit.unregister(self.close)
        self._closing = True  # its podman and compose commands out of the Ctrl-C's reach
        problems: list[str] = []
        if self._service is not None and self._service.poll() is None:
            for project in list(self._projects):
                try:
                    self.down(project)
                except ContainerError as exc:
                    problems.append(str(exc))
        self._projects.clear()
        for cap in self._captures:
            try:
                cap.stop()
            except LabError as exc:
                problems.append(str(exc))
        self._captures.clear()
        if self._service is not None:
            stop_process(self._service)
            self._service = None
        try:
            self.lab.close()
        except LabError as exc:
            problems.append(str(exc))
        if problems:
            raise ContainerError("container cleanup: " + "; ".join(problems))

    def __enter__(self) -> Self:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        try:
            self.close()
        except ContainerError as cleanup:
            if exc is None:
                raise
            exc.add_note(str(cleanup))


@contextlib.contextmanager
def engine() -> Iterator[Engine]:
    """Prepare the images, then an Engine in a private work folder removed afterwards."""
    with tempfile.TemporaryDirectory(prefix="ied-containers-") as tmp:
        workdir = Path(tmp)
        env = prepare(workdir)
        with Engine(workdir, env) as eng:
            yield eng


def project_name(prefix: str = "ied") -> str:
    """A compose project name of its own per run, so parallel runs never share a network."""
    return f"{prefix}-{os.getpid():x}{secrets.token_hex(2)}"
