"""Every package names its public API in `__all__`, and those names are what they say."""

from __future__ import annotations

import importlib
import pkgutil
import subprocess
import sys

import pytest

import ied

PACKAGES = sorted(m.name for m in pkgutil.walk_packages(ied.__path__, "ied.") if m.ispkg)


def test_every_package_is_listed() -> None:
    assert "ied.goose" in PACKAGES and "ied.commands" in PACKAGES


@pytest.mark.parametrize("name", PACKAGES)
def test_package_exports_resolve_to_their_modules(name: str) -> None:
    package = importlib.import_module(name)
    assert isinstance(package.__all__, list)
    assert package.__all__ == sorted(set(package.__all__))
    namespace: dict[str, object] = {}
    exec(f"from {name} import *", namespace)  # the star import is what is tested
    for export in package.__all__:
        value = getattr(package, export)
        assert namespace[export] is value
        home = getattr(value, "__module__", None)
        if home is not None and home.startswith("ied."):
            assert home.startswith(f"{name}."), f"{name}.{export} comes from {home}"
    assert set(package.__all__) <= set(dir(package))
    submodules = {m.name for m in pkgutil.iter_modules(package.__path__)}
    assert not submodules & set(package.__all__), "an export would hide a module of that name"


@pytest.mark.parametrize("name", PACKAGES)
def test_unknown_name_is_an_attribute_error(name: str) -> None:
    with pytest.raises(AttributeError, match="no attribute 'no_such_name'"):
        _ = importlib.import_module(name).no_such_name


def test_importing_a_package_loads_none_of_its_modules() -> None:
    """`import ied.fleet` must not pull in matplotlib, nor any module behind its names."""
    code = ("import sys, ied.fleet, ied.scl, ied.grid; "
            "print(sorted(m for m in sys.modules if m.startswith(('ied.fleet.', 'ied.scl.', "
            "'ied.grid.')) or m == 'matplotlib'))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.strip()
    assert out == "[]"
