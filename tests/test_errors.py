"""ied.errors: every exception class the package defines is an IedError, so `ied` reports
each as one line with its exit code; and each keeps the Python bases callers catch it by."""

from __future__ import annotations

import importlib
import inspect
import pkgutil

import pytest

import ied
from ied.errors import (
    EXIT_BAD_INPUT,
    EXIT_CHECK_FAILED,
    EXIT_LINK_ERROR,
    IedError,
    LinkFailure,
    UsageError,
)


def defined_exceptions() -> list[type[BaseException]]:
    """Every exception class defined in a module of the package (not imported into it)."""
    found = []
    for info in pkgutil.walk_packages(ied.__path__, "ied."):
        if info.name == "ied.__main__":  # runs the command line when imported
            continue
        module = importlib.import_module(info.name)
        found += [obj for obj in vars(module).values()
                  if inspect.isclass(obj) and issubclass(obj, BaseException)
                  and obj.__module__ == module.__name__]
    return found


EXCEPTIONS = defined_exceptions()


def test_the_walk_finds_the_packages_errors() -> None:
    names = {cls.__qualname__ for cls in EXCEPTIONS}
    assert {"IedError", "SclError", "LinkError", "LabError", "ContainerError"} <= names


@pytest.mark.parametrize("cls", EXCEPTIONS, ids=lambda cls: f"{cls.__module__}.{cls.__name__}")
def test_every_exception_is_an_ied_error_with_an_exit_code(cls: type[BaseException]) -> None:
    assert issubclass(cls, IedError)
    assert cls.exit_code in (EXIT_CHECK_FAILED, EXIT_BAD_INPUT, EXIT_LINK_ERROR)  # type: ignore[attr-defined]


def test_the_kinds_carry_the_readmes_codes() -> None:
    assert (IedError.exit_code, UsageError.exit_code, LinkFailure.exit_code) == (1, 2, 3)


# The kind each package's error is (docstrings say why), and the Python base it kept.
KINDS = [
    ("ied.ber.DecodeError", UsageError, ValueError),
    ("ied.link.pcap.PcapError", UsageError, Exception),
    ("ied.link.base.LinkError", LinkFailure, Exception),
    ("ied.scl.errors.SclError", UsageError, ValueError),
    ("ied.scl.errors.ConfigError", UsageError, ValueError),
    ("ied.grid.model.GridModelError", UsageError, ValueError),
    ("ied.grid.faults.FaultError", UsageError, ValueError),
    ("ied.grid.scenario.ScenarioError", UsageError, ValueError),
    ("ied.grid.topology.GridConfigError", UsageError, ValueError),
    ("ied.grid.steady.OperatingPointError", UsageError, RuntimeError),
    ("ied.fleet.lab.LabError", LinkFailure, Exception),
    ("ied.fleet.containers.ContainerError", LinkFailure, Exception),
    ("ied.fleet.containers.Unavailable", LinkFailure, Exception),
    ("ied.runtime.child_output.ProcessLineError", LinkFailure, RuntimeError),
    ("ied.bench.libiec.LibiecUnavailable", LinkFailure, RuntimeError),
    ("ied.bench.latency.BenchError", LinkFailure, RuntimeError),
]


@pytest.mark.parametrize(("path", "kind", "python_base"), KINDS, ids=[k[0] for k in KINDS])
def test_each_error_is_its_kind_and_keeps_its_python_base(path: str, kind: type[IedError],
                                                         python_base: type) -> None:
    module, name = path.rsplit(".", 1)
    cls = getattr(importlib.import_module(module), name)
    assert issubclass(cls, kind) and issubclass(cls, python_base)
    assert cls.exit_code == kind.exit_code


def test_the_table_above_names_every_error_of_the_packages() -> None:
    base = {IedError, UsageError, LinkFailure}
    assert {f"{c.__module__}.{c.__name__}" for c in EXCEPTIONS if c not in base} == {
        path for path, _, _ in KINDS}
