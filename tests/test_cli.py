"""`ied`'s one error path: a handler's IedError becomes `ied COMMAND: message` on stderr and
its exit code; and every subcommand refuses bad input with exit 2, one line, no traceback,
before it opens a link or builds a lab (so none of this needs root)."""

from __future__ import annotations

import argparse
import os
import signal
import subprocess
import sys
import types
from collections.abc import Callable
from pathlib import Path

import pytest

import ied.cli
from ied.errors import EXIT_BAD_INPUT, IedError, LinkFailure, UsageError
from ied.link.base import LinkError
from ied.runtime.termination import deferred
from ied.scl.errors import SclError

REPO = Path(__file__).resolve().parents[1]
MISSING = "no-such-dir"  # relative to the checkout, where nothing has this name

# A bad input per subcommand, and words its message must hold.
BAD_INPUT: dict[str, tuple[list[str], str]] = {
    "decode": (["decode", f"{MISSING}/none.pcap"], "none.pcap"),
    "demo": (["demo", "--changes", "0"], "--changes"),
    "bench": (["bench", "nope"], "invalid choice: 'nope'"),
    "publish": (["publish", "--iface", "eth0", "--appid", "0x4000"], "APPID 0x4000"),
    "subscribe": (["subscribe", "--iface", "eth0", "--count", "0"], "--count"),
    "capture": (["capture", "--iface", "eth0", "-w", "x.pcap", "--count", "0"], "--count"),
    "relay": (["relay", "--scl", f"{MISSING}/none.scd", "--ied", "R12", "--iface", "eth0"],
              "none.scd"),
    "grid": (["grid", "--scl", f"{MISSING}/none.scd", "--iface", "eth0"], "none.scd"),
    "fleet": (["fleet", "--scenario", f"{MISSING}/none.yaml"], "none.yaml"),
    "impair": (["impair", "--port", "R12=h2-R12", "--spec", "loss=20%"], "--port 'R12=h2-R12'"),
    "paper": (["paper", "--tables", "x"], "unknown tables: X"),
    "settings": (["settings", "derive", "--relays", "R99"], "unknown relays: R99"),
    "scl": (["scl", "inspect", f"{MISSING}/none.scd"], "none.scd"),
    "keys": (["keys", "generate", "--scl", f"{MISSING}/none.scd", "-o", f"{MISSING}/k.yaml"],
             "none.scd"),
    "status": (["status", "NOPE", "--socket", f"{MISSING}/NOPE.sock"], "NOPE is not running"),
    "top": (["top", "--run-dir", MISSING], "no such folder"),
    "containers": (["containers", "up", "--detach"], "--detach"),
}
ARGPARSE_REFUSES = {"bench"}  # no input of its own to check: argparse's usage, then one line


def subcommands_of(parser: argparse.ArgumentParser) -> set[str]:
    (action,) = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    return set(action.choices)


def subcommands() -> set[str]:
    return subcommands_of(ied.cli.build_parser())


def test_every_subcommand_has_a_bad_input_case() -> None:
    assert set(BAD_INPUT) == subcommands()


@pytest.mark.parametrize("command", sorted(BAD_INPUT))
def test_bad_input_is_exit_2_and_one_line(command: str) -> None:
    argv, words = BAD_INPUT[command]
    done = subprocess.run([sys.executable, "-m", "ied", *argv], cwd=REPO, capture_output=True,
                          text=True, timeout=120, check=False,
                          env={**os.environ, "PYTHONPATH": str(REPO)})
    assert done.returncode == EXIT_BAD_INPUT, done.stderr
    assert "Traceback" not in done.stderr
    lines = done.stderr.strip().splitlines()
    if command in ARGPARSE_REFUSES:
        assert lines[0].startswith(f"usage: ied {command}")
        lines = lines[-1:]
    assert len(lines) == 1, done.stderr
    assert lines[0].startswith(f"ied {command}: ") and words in lines[0], done.stderr
    assert done.stdout == ""


# Every daemon that takes a key file, with inputs that are good but for that file.
SCD = str(REPO / "scl" / "microgrid.scd")
KEYED: dict[str, list[str]] = {
    "relay": ["relay", "--scl", SCD, "--ied", "R12", "--iface", "eth0"],
    "grid": ["grid", "--scl", SCD, "--iface", "eth0"],
    "fleet": ["fleet", "--relays", "R12,R21"],
    "publish": ["publish", "--iface", "eth0"],
    "subscribe": ["subscribe", "--iface", "eth0"],
}
BAD_KEY_FILES = {
    "missing": (None, "k.yaml"),
    "not a mapping": ("[1, 2]", "expected a mapping"),
    "short key": ("a: {keys: [{id: 1, key: '0011'}]}", "2 octets"),
}


@pytest.mark.parametrize("problem", sorted(BAD_KEY_FILES))
@pytest.mark.parametrize("command", sorted(KEYED))
def test_a_bad_key_file_is_exit_2_and_one_line(command: str, problem: str,
                                               tmp_path: Path) -> None:
    text, words = BAD_KEY_FILES[problem]
    keys = tmp_path / "k.yaml"
    if text is not None:
        keys.write_text(text)
    done = subprocess.run([sys.executable, "-m", "ied", *KEYED[command], "--keys", str(keys)],
                          cwd=REPO, capture_output=True, text=True, timeout=120, check=False,
                          env={**os.environ, "PYTHONPATH": str(REPO)})
    assert done.returncode == EXIT_BAD_INPUT, done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in done.stderr, done.stderr
    assert lines[0].startswith(f"ied {command}: ") and words in lines[0], done.stderr


def probe_command(monkeypatch: pytest.MonkeyPatch,
                  func: Callable[[argparse.Namespace], int]) -> None:
    """`ied probe` as the only command, running `func`."""
    def register(subparsers: argparse._SubParsersAction) -> None:
        subparsers.add_parser("probe").set_defaults(func=func)

    module = types.ModuleType("probe_command")
    module.register = register  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, module.__name__, module)
    monkeypatch.setattr(ied.cli, "COMMAND_MODULES", (module.__name__,))


@pytest.mark.parametrize("error", [
    IedError("the run failed"), UsageError("bad flag"), LinkFailure("no interface"),
    SclError("no IED 'X'", file="a.scd", line=3), LinkError("eth9: no such device"),
], ids=lambda error: type(error).__name__)
def test_main_reports_an_ied_error_as_one_line_with_its_code(
        error: IedError, monkeypatch: pytest.MonkeyPatch,
        capsys: pytest.CaptureFixture[str]) -> None:
    def fail(args: argparse.Namespace) -> int:
        raise error

    probe_command(monkeypatch, fail)
    assert ied.cli.main(["probe"]) == error.exit_code
    captured = capsys.readouterr()
    assert (captured.out, captured.err) == ("", f"ied probe: {error}\n")


@pytest.mark.parametrize(("signum", "code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_an_error_a_stop_signal_cut_short_is_still_said(
        signum: int, code: int, monkeypatch: pytest.MonkeyPatch,
        capsys: pytest.CaptureFixture[str]) -> None:
    """A clean-up that fails while a signal is held (deferred): the exit is the signal's,
    and the failure is still on stderr."""
    def clean_up(args: argparse.Namespace) -> int:
        with deferred():
            os.kill(os.getpid(), signum)
            raise LinkFailure("networks left after down")

    probe_command(monkeypatch, clean_up)
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        try:
            returned = ied.cli.main(["probe"])
        except SystemExit as stop:
            returned = stop.code  # type: ignore[assignment]
    finally:
        signal.signal(signal.SIGINT, previous)
    assert returned == code
    assert capsys.readouterr().err == "ied probe: networks left after down\n"


def test_a_clean_up_note_on_an_interrupt_is_still_said(
        monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    """A clean-up that failed as a Ctrl-C unwound it adds a note (Engine.__exit__)."""
    def interrupted(args: argparse.Namespace) -> int:
        stop = KeyboardInterrupt()
        stop.add_note("container cleanup: networks left after down")
        raise stop

    probe_command(monkeypatch, interrupted)
    assert ied.cli.main(["probe"]) == 130
    assert capsys.readouterr().err == "ied probe: container cleanup: networks left after down\n"


def test_a_named_command_imports_its_module_alone() -> None:
    """A fleet starts 40 `ied relay` processes: none of them imports the other commands
    (benches, the fleet runner, numpy). A fresh interpreter, since this one has them all."""
    probe = ("import sys, ied.cli; ied.cli.build_parser(['relay']); "
             "print(sorted(m for m in sys.modules if m.startswith('ied.commands.')))")
    done = subprocess.run([sys.executable, "-c", probe], cwd=REPO, capture_output=True,
                          text=True, timeout=120, check=True,
                          env={**os.environ, "PYTHONPATH": str(REPO)})
    assert done.stdout.split() == ["['ied.commands.common',", "'ied.commands.relay']"]


@pytest.mark.parametrize("argv", [[], ["--help"], ["no-such-command"], ["-h", "relay"]])
def test_anything_but_a_command_first_builds_every_command(argv: list[str]) -> None:
    assert subcommands_of(ied.cli.build_parser(argv)) == subcommands()
