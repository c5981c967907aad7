"""The package's one exception family: every error ied raises on purpose derives from
`IedError` and carries the exit code `ied` returns for it, so the command line catches it in
one place (ied.cli.main) and prints it as one line, never as a traceback.

Each package keeps its own class (SclError, LinkError, ...) for callers that catch one kind,
derived from `UsageError` or `LinkFailure` below; classes that are also ValueError or
RuntimeError stay so, for callers that catch those.
"""

from __future__ import annotations

EXIT_OK = 0
EXIT_CHECK_FAILED = 1
EXIT_BAD_INPUT = 2
EXIT_LINK_ERROR = 3


class IedError(Exception):
    """Something a command could not do, said in one line for the operator. Raised as
    such, the run itself failed (exit 1); the subclasses say why otherwise."""

    exit_code: int = EXIT_CHECK_FAILED


class UsageError(IedError):
    """Bad input or configuration: a flag, a file or a value the operator gave (exit 2).
    Running again with the same input fails the same way."""

    exit_code = EXIT_BAD_INPUT


class LinkFailure(IedError):
    """The network under a command or the machine's means of making one: an interface, a
    permission, a lab namespace and what runs in it, a container engine (exit 3). The input
    may be fine; the host is not."""

    exit_code = EXIT_LINK_ERROR
