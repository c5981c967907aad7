"""The `ied` command: a thin dispatcher over each area's own command module.

Each area registers its subcommands in `COMMAND_MODULES`; a module exposes
`register(subparsers)` and sets `func` on its parsers. A handler returns the exit code.
Exit codes: 0 ok, 1 a check failed (e.g. --strict), 2 bad input or configuration,
3 link (network interface) error.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

COMMAND_MODULES: tuple[str, ...] = (
    "ied.commands.decode",
    "ied.commands.demo",
    "ied.commands.bench",
    "ied.commands.publish",
    "ied.commands.subscribe",
    "ied.commands.relay",
    "ied.commands.grid",
    "ied.commands.fleet",
    "ied.commands.paper",
    "ied.commands.settings",
    "ied.commands.scl",
    "ied.commands.status",
    "ied.commands.top",
)

EXIT_OK = 0
EXIT_CHECK_FAILED = 1
EXIT_BAD_INPUT = 2
EXIT_LINK_ERROR = 3


class CommandError(Exception):
    """A failure reported to the operator as one line, with the command's exit code."""

    exit_code = EXIT_BAD_INPUT


class UsageError(CommandError):
    """Bad input or configuration from the operator: exit code 2."""


class LinkFailure(CommandError):
    """The network interface could not be opened or used: exit code 3."""

    exit_code = EXIT_LINK_ERROR


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="ied", description=__doc__.splitlines()[0])
    subparsers = parser.add_subparsers(dest="command", required=True)
    for name in COMMAND_MODULES:
        importlib.import_module(name).register(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except CommandError as exc:
        print(f"ied {args.command}: {exc}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:  # output piped into e.g. `head`, which stopped reading
        sys.stderr.close()
        return 0


if __name__ == "__main__":
    sys.exit(main())
