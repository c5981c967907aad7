"""`ied containers`: docker-compose.yml run with podman behind the Docker Compose binary,
without a Docker engine (ied.fleet.containers), then everything taken down again.

    sudo ied containers [--capture out/fleet.pcap] [--project NAME] [COMPOSE ARGS (up)]

Exit codes as every command's: 2 for compose arguments it cannot honour, 3 when the host
cannot run the recipe (not root, podman or compose missing, a step failing), 1 when
compose itself exits non-zero; 130 after Ctrl-C and 143 after SIGTERM, each once compose
has stopped its containers and everything is taken down.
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
        with deferred():  # a SIGTERM now would leave a compose nobody waits for
            proc = subprocess.Popen(eng.compose_command(args.project, *compose_args),
                                    env=eng.env)
        try:
            code = proc.wait()
        except KeyboardInterrupt:
            # A terminal's Ctrl-C reached compose too (our process group, in the
            # foreground); a SIGINT sent to this process alone did not
            _stopped(proc, tell=not _terminal_interrupted())
            raise  # 130, once the engine has taken everything down
        except SystemExit:  # SIGTERM, to this process alone
            _stopped(proc, tell=True)
            raise  # 143, likewise
    if code != 0:
        raise IedError(f"compose exited with code {code}")
    return EXIT_OK


def _terminal_interrupted() -> bool:
    """Whether this process is in its controlling terminal's foreground process group,
    which a Ctrl-C there reaches whole."""
    try:
        fd = os.open("/dev/tty", os.O_RDONLY)
    except OSError:  # no controlling terminal
        return False
    try:
        return os.tcgetpgrp(fd) == os.getpgrp()
    except OSError:
        return False
    finally:
        os.close(fd)


def _tree(pid: int) -> list[int]:
    """`pid` and its descendants, from /proc."""
    children: dict[int, list[int]] = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:  # gone meanwhile
                continue
            parent = int(stat.rsplit(")", 1)[1].split()[1])
            children.setdefault(parent, []).append(int(entry.name))
    tree, i = [pid], 0
    while i < len(tree):
        tree += children.get(tree[i], [])
        i += 1
    return tree


def _stopped(proc: subprocess.Popen[bytes], *, tell: bool) -> None:
    """Wait while compose stops its containers, first telling it with SIGINT, as a
    terminal's Ctrl-C would, when `tell`: to every process of its tree, since `docker
    compose` is the docker CLI with compose as its plugin, and the CLI passes no SIGINT on.
    SIGKILL to the tree after COMPOSE_TIMEOUT."""
    for signum, wait in ((signal.SIGINT if tell else None, COMPOSE_TIMEOUT),
                         (signal.SIGKILL, None)):
        if signum is not None:
            for pid in _tree(proc.pid):
                with contextlib.suppress(ProcessLookupError):
                    os.kill(pid, signum)
        try:
            proc.wait(wait)
            return
        except subprocess.TimeoutExpired:
            continue
