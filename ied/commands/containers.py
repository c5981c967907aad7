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
        job = ComposeJob(eng.compose_command(args.project, *compose_args), eng.env,
                         under_cli=eng.compose_argv[0] == "docker")
        code = job.run()
    if code == 128 + signal.SIGINT and job.terminal_given:  # a Ctrl-C typed there
        raise KeyboardInterrupt
    if code != 0:
        raise IedError(f"compose exited with code {code}")
    return EXIT_OK


class ComposeJob:
    """Compose run to its end as a job of its own, as a shell runs one. With no controlling
    terminal, in a process group of its own; in the terminal's foreground, in a group of its
    own that gets the foreground while it runs, so a Ctrl-C typed there reaches compose
    alone, once, and a Ctrl-Z stops compose and then this process, as a job stops (`fg`
    resumes both); in the background of a terminal, in this process's group, which `fg`
    brings back whole. A signal that reaches this process (SIGTERM, `kill -INT`, `timeout`)
    was meant for it: compose is told to stop, once (`_stop`)."""

    def __init__(self, argv: list[str], env: dict[str, str], *, under_cli: bool) -> None:
        self.argv, self.env, self.under_cli = argv, env, under_cli
        self.terminal_given = False  # compose has the terminal's foreground
        self.own_group = False       # compose runs in a process group of its own

    def run(self) -> int:
        """Compose's exit code."""
        proc: subprocess.Popen[bytes] | None = None
        terminal, background = _controlling_terminal()
        try:
            with deferred():  # a signal now would leave a compose nobody stops
                self.own_group = not background
                proc = subprocess.Popen(self.argv, env=self.env,
                                        process_group=0 if self.own_group else None)
                if terminal is not None and self.own_group:
                    self.terminal_given = _hand_terminal(terminal, proc.pid)
                    with contextlib.suppress(ProcessLookupError):  # stopped by a touch of
                        os.killpg(proc.pid, signal.SIGCONT)        # the terminal before
            return self._wait(proc, terminal)
        except (KeyboardInterrupt, SystemExit):
            if proc is not None:
                with deferred():  # a second signal waits: compose is stopping
                    self._stop(proc)
            raise  # 130 or 143, once the engine has taken everything down
        finally:
            if terminal is not None:
                with deferred():
                    if self.terminal_given:
                        _hand_terminal(terminal, os.getpgrp())
                    os.close(terminal)

    def _wait(self, proc: subprocess.Popen[bytes], terminal: int | None) -> int:
        """Wait for compose's end. As its job's shell, when the terminal stops compose
        (Ctrl-Z), take the terminal back and stop too; on resuming, give it back if this
        process has it, and let compose go on. In this process's group (the background of
        a terminal) or with no terminal, a stop is the shell's or the sender's business."""
        while True:
            _, status = os.waitpid(proc.pid, os.WUNTRACED)
            if not os.WIFSTOPPED(status):
                proc.returncode = os.waitstatus_to_exitcode(status)
                return proc.returncode
            if terminal is None or not self.own_group:
                continue
            if os.WSTOPSIG(status) in (signal.SIGTTIN, signal.SIGTTOU) and \
                    self.terminal_given and _foreground_is(terminal, proc.pid):
                with contextlib.suppress(ProcessLookupError):  # stopped before it had the
                    os.killpg(proc.pid, signal.SIGCONT)        # terminal: it has it now
                continue
            if self.terminal_given:
                _hand_terminal(terminal, os.getpgrp())
            os.kill(os.getpid(), signal.SIGSTOP)  # here until `fg` or `bg`
            self.terminal_given = (_foreground_is(terminal, os.getpgrp())
                                   and _hand_terminal(terminal, proc.pid))
            with contextlib.suppress(ProcessLookupError):
                os.killpg(proc.pid, signal.SIGCONT)

    def _stop(self, proc: subprocess.Popen[bytes]) -> None:
        """SIGINT to compose, as a terminal's Ctrl-C, then wait while it stops its
        containers; SIGKILL after COMPOSE_TIMEOUT. Under `docker compose`, compose is the
        plugin the docker CLI runs: it alone is told (the CLI passes no SIGINT on; newer
        ones tell the plugin themselves, and compose takes a second as "force")."""
        if proc.poll() is not None:
            return
        target = self._compose_pid(proc)
        with contextlib.suppress(ProcessLookupError):
            if self.own_group:
                os.killpg(proc.pid, signal.SIGCONT)  # one stopped by Ctrl-Z hears it too
            os.kill(target, signal.SIGINT)
        try:
            proc.wait(COMPOSE_TIMEOUT)
        except subprocess.TimeoutExpired:
            with contextlib.suppress(ProcessLookupError):
                if self.own_group:
                    os.killpg(proc.pid, signal.SIGKILL)
                else:
                    os.kill(target, signal.SIGKILL)
                    os.kill(proc.pid, signal.SIGKILL)
            proc.wait()

    def _compose_pid(self, proc: subprocess.Popen[bytes]) -> int:
        """The compose process: the docker CLI's child under `docker compose` (looked for
        for up to a second after the CLI's start), else the one started."""
        if not self.under_cli:
            return proc.pid
        deadline = time.monotonic() + 1.0
        while not (children := _children(proc.pid)) and time.monotonic() < deadline:
            time.sleep(0.01)  # the CLI execs its plugin within milliseconds of its start
        return children[0] if children else proc.pid


def _controlling_terminal() -> tuple[int | None, bool]:
    """A descriptor of the controlling terminal (None: there is none), and whether this
    process is in its background."""
    try:
        fd = os.open("/dev/tty", os.O_RDWR | os.O_NOCTTY)
    except OSError:
        return None, False
    background = not _foreground_is(fd, os.getpgrp())
    return fd, background


def _foreground_is(fd: int, group: int) -> bool:
    try:
        return os.tcgetpgrp(fd) == group
    except OSError:
        return False


def _hand_terminal(fd: int, group: int) -> bool:
    """Make `group` the terminal's foreground process group; False if it is gone. This
    process may be in the background then, where the kernel would stop it for that with
    SIGTTOU."""
    previous = signal.signal(signal.SIGTTOU, signal.SIG_IGN)
    try:
        os.tcsetpgrp(fd, group)
        return True
    except OSError:
        return False
    finally:
        signal.signal(signal.SIGTTOU, previous)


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
