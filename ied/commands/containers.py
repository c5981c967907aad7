"""`ied containers`: docker-compose.yml run with podman behind the Docker Compose binary,
without a Docker engine (ied.fleet.containers), then everything taken down again.

    sudo ied containers [--capture out/fleet.pcap] [--project NAME] [COMPOSE ARGS (up)]

Exit codes as every command's: 2 for compose arguments it cannot honour, 3 when the host
cannot run the recipe (not root, podman or compose missing, a step failing), 1 when
compose itself exits non-zero; 130 after Ctrl-C and 143 after SIGTERM, each once compose
has stopped its containers and everything is taken down (docs/containers.md, step 8).
"""

from __future__ import annotations

import argparse
import contextlib
import os
import signal
import subprocess
from pathlib import Path

from ied.errors import EXIT_OK, IedError, UsageError
from ied.fleet.containers import COMPOSE_TIMEOUT, Unavailable, engine
from ied.runtime.logging import configure
from ied.runtime.termination import deferred


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "containers", help="run docker-compose.yml with podman (root), then take it down",
        description="Run docker-compose.yml with podman (root): the compose arguments as "
                    "given, then everything is taken down again.")
    p.add_argument("--capture", type=Path, help="write a pcap of the compose network")
    p.add_argument("--project", default="ied-microgrid", help="compose project name")
    p.add_argument("compose_args", nargs=argparse.REMAINDER,
                   help="compose command and options (default: up)")
    p.set_defaults(func=run)


def compose_arguments(given: list[str]) -> list[str]:
    """The compose command line to run (`up` when none is given); UsageError for one that
    would outlive the run or build the image compose must not build here."""
    args = (given[1:] if given[:1] == ["--"] else given) or ["up"]
    if {"-d", "--detach"} & set(args):
        raise UsageError("no --detach: everything is taken down as soon as compose returns")
    if "--build" in args or args[:1] == ["build"]:
        raise UsageError("no compose build here: the image is built before compose runs")
    return args


def run(args: argparse.Namespace) -> int:
    compose_args = compose_arguments(args.compose_args)
    if os.geteuid() != 0:
        raise Unavailable("needs root (network namespaces, podman)")
    configure()
    with engine() as eng:
        if args.capture:
            eng.compose(args.project, "create")
            args.capture.parent.mkdir(parents=True, exist_ok=True)
            eng.capture(args.project, args.capture.resolve())
        code = _compose(eng.compose_command(args.project, *compose_args), eng.env)
    if code == 128 + signal.SIGINT:  # a Ctrl-C typed on the terminal reached compose
        raise KeyboardInterrupt
    if code != 0:
        raise IedError(f"compose exited with code {code}")
    return EXIT_OK


def _compose(argv: list[str], env: dict[str, str]) -> int:
    """Run compose to its end as a job of its own, as a shell does: in a process group of
    its own, given the terminal's foreground while it runs when this process has it. A
    Ctrl-C typed there then reaches compose alone, once; a signal that reaches this
    process (SIGTERM, `kill -INT`, `timeout`) was meant for it alone, and compose is told
    to stop, once (`_stop`). Compose's exit code."""
    proc: subprocess.Popen[bytes] | None = None
    terminal = _foreground_terminal()
    try:
        with deferred():  # a signal now would leave a compose nobody stops
            proc = subprocess.Popen(argv, env=env, process_group=0)
            if terminal is not None:
                _hand_terminal(terminal, proc.pid)
        return proc.wait()
    except (KeyboardInterrupt, SystemExit):
        if proc is not None:
            with deferred():  # a second signal waits: compose is stopping
                _stop(proc)
        raise  # 130 or 143, once the engine has taken everything down
    finally:
        if terminal is not None:
            _hand_terminal(terminal, os.getpgrp())
            os.close(terminal)


def _foreground_terminal() -> int | None:
    """A descriptor of the controlling terminal when this process is in its foreground
    process group; None otherwise (no terminal, a background job, a service)."""
    try:
        fd = os.open("/dev/tty", os.O_RDWR | os.O_NOCTTY)
    except OSError:
        return None
    try:
        if os.tcgetpgrp(fd) == os.getpgrp():
            return fd
    except OSError:
        pass
    os.close(fd)
    return None


def _hand_terminal(fd: int, group: int) -> None:
    """Make `group` the terminal's foreground process group. This process may be in the
    background then, where the kernel would stop it for that with SIGTTOU."""
    previous = signal.signal(signal.SIGTTOU, signal.SIG_IGN)
    try:
        with contextlib.suppress(OSError):  # the group gone already
            os.tcsetpgrp(fd, group)
    finally:
        signal.signal(signal.SIGTTOU, previous)


def _descendants(pid: int) -> list[int]:
    """The processes below `pid`, from /proc."""
    children: dict[int, list[int]] = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:  # gone meanwhile
                continue
            parent = int(stat.rsplit(")", 1)[1].split()[1])
            children.setdefault(parent, []).append(int(entry.name))
    below, i = list(children.get(pid, [])), 0
    while i < len(below):
        below += children.get(below[i], [])
        i += 1
    return below


def _stop(proc: subprocess.Popen[bytes]) -> None:
    """SIGINT to compose, as a terminal's Ctrl-C, then wait while it stops its containers;
    SIGKILL to its process group after COMPOSE_TIMEOUT. Under `docker compose` compose is
    the docker CLI's plugin, below it: the plugin alone is told, since the CLI passes no
    SIGINT on, or (newer CLIs) tells the plugin itself, and compose takes a second one as
    "force"."""
    if proc.poll() is not None:
        return
    for pid in _descendants(proc.pid) or [proc.pid]:
        with contextlib.suppress(ProcessLookupError):
            os.kill(pid, signal.SIGINT)
    try:
        proc.wait(COMPOSE_TIMEOUT)
    except subprocess.TimeoutExpired:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
