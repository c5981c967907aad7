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
import time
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
        code = _compose(eng.compose_command(args.project, *compose_args), eng.env,
                        under_cli=eng.compose_argv[0] == "docker")
    if code != 0:
        raise IedError(f"compose exited with code {code}")
    return EXIT_OK


def _compose(argv: list[str], env: dict[str, str], *, under_cli: bool) -> int:
    """Run compose to its end in this process's group, where the terminal's Ctrl-C and
    Ctrl-Z reach it as they reach this process (an interactive compose command keeps its
    terminal). A stop signal that reached this process alone (SIGTERM, `kill -INT`) is
    passed on as compose's own stop, a SIGINT (`_stop`). Compose's exit code."""
    proc: subprocess.Popen[bytes] | None = None
    try:
        with deferred():  # a signal now would leave a compose nobody stops
            proc = subprocess.Popen(argv, env=env)
        return proc.wait()
    except (KeyboardInterrupt, SystemExit) as stop:
        if proc is not None:
            # A Ctrl-C typed on the terminal reached compose too: told again, compose
            # would take it as "force"
            typed = isinstance(stop, KeyboardInterrupt) and _in_terminal_foreground()
            with deferred():  # a second signal waits: compose is stopping
                _stop(proc, under_cli=under_cli, tell=not typed)
        raise  # 130 or 143, once the engine has taken everything down


def _in_terminal_foreground() -> bool:
    """Whether this process is in its controlling terminal's foreground process group,
    which a Ctrl-C typed there reaches whole."""
    try:
        fd = os.open("/dev/tty", os.O_RDONLY | os.O_NOCTTY)
    except OSError:  # no controlling terminal
        return False
    try:
        return os.tcgetpgrp(fd) == os.getpgrp()
    except OSError:
        return False
    finally:
        os.close(fd)


def _children(pid: int) -> list[int]:
    """The processes whose parent is `pid`, from /proc."""
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:  # gone meanwhile
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                found.append(int(entry.name))
    return found


def _stop(proc: subprocess.Popen[bytes], *, under_cli: bool, tell: bool) -> None:
    """Wait while compose stops its containers, first sending it a SIGINT, as a
    terminal's Ctrl-C, when `tell`; SIGKILL after COMPOSE_TIMEOUT. Under `docker compose`,
    compose is the plugin the docker CLI runs (its child, looked for up to a second after
    the CLI's start): it alone is told, since the CLI passes no SIGINT on, and newer ones
    tell the plugin themselves, which compose would take as a second, "force"."""
    if proc.poll() is not None:
        return
    targets = [proc.pid]
    if under_cli:
        deadline = time.monotonic() + 1.0
        while not (plugin := _children(proc.pid)) and time.monotonic() < deadline:
            time.sleep(0.01)  # the CLI execs its plugin within milliseconds of its start
        targets = plugin or targets
    if tell:
        with contextlib.suppress(ProcessLookupError):
            os.kill(targets[0], signal.SIGINT)
    try:
        proc.wait(COMPOSE_TIMEOUT)
    except subprocess.TimeoutExpired:
        for pid in {*targets, proc.pid}:
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, signal.SIGKILL)
        proc.wait()
