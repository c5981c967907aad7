"""The `ied` command: a thin dispatcher over each area's own command module.

Each area registers its subcommands in `COMMAND_MODULES`; a module exposes
`register(subparsers)` and sets `func` on its parsers. A handler returns the exit code.
Exit codes (ied.errors): 0 ok, 1 a check or the run failed, 2 bad input or configuration,
3 link or lab error; 130 after SIGINT, 143 after SIGTERM.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

from ied.config_paths import find_defaults
from ied.errors import IedError
from ied.runtime.termination import sigterm_unwinds

COMMAND_MODULES: tuple[str, ...] = (
    "ied.commands.decode",
    "ied.commands.demo",
    "ied.commands.bench",
    "ied.commands.publish",
    "ied.commands.subscribe",
    "ied.commands.capture",
    "ied.commands.relay",
    "ied.commands.grid",
    "ied.commands.fleet",
    "ied.commands.impair",
    "ied.commands.paper",
    "ied.commands.settings",
    "ied.commands.scl",
    "ied.commands.keys",
    "ied.commands.status",
    "ied.commands.top",
    "ied.commands.containers",
)


def build_parser(argv: Sequence[str] = ()) -> argparse.ArgumentParser:
    """Every command's parser; with `argv` naming a command (its module ied.commands.<name>),
    that command's alone. Each relay of a fleet is an `ied relay` process: importing the
    other commands (the benches, the fleet runner, numpy) cost each one 0.35 s of CPU."""
    parser = argparse.ArgumentParser(prog="ied", description=__doc__.splitlines()[0])
    subparsers = parser.add_subparsers(dest="command", required=True)
    named = f"ied.commands.{argv[0]}" if argv else ""
    for name in (named,) if named in COMMAND_MODULES else COMMAND_MODULES:
        importlib.import_module(name).register(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    args = build_parser(argv).parse_args(argv)
    try:
        with sigterm_unwinds():
            find_defaults(args)
            return int(args.func(args) or 0)
    except IedError as exc:  # every deliberate error: one line, its exit code
        print(f"ied {args.command}: {exc}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt as exc:
        _report_cut_short(args.command, exc)
        return 130
    except SystemExit as exc:  # SIGTERM (ied.runtime.termination)
        _report_cut_short(args.command, exc)
        raise
    except BrokenPipeError:  # output piped into e.g. `head`, which stopped reading
        sys.stderr.close()
        return 0


def _report_cut_short(command: str, stop: BaseException) -> None:
    """A clean-up's failure that came with the stop, still said, or a leak would go
    unseen: an error the stop replaced (one that failed while the signal was held, as
    ied.runtime.termination.deferred raises it), and the notes a clean-up added to the
    stop as it unwound (ied.fleet.containers.Engine)."""
    said = [str(stop.__context__)] if isinstance(stop.__context__, IedError) else []
    for line in [*said, *getattr(stop, "__notes__", [])]:
        print(f"ied {command}: {line}", file=sys.stderr)


if __name__ == "__main__":
    sys.exit(main())
