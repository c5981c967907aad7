"""A package's public names, in one table, imported on first use.

Each package lists what it offers in its `__init__.py` (`__all__`), so a reader finds the
API without opening every module, and `from ied.goose import GoosePdu` works. The modules
behind the names load only when a name is first used (PEP 562): importing `ied.fleet` does
not pull in matplotlib, and no import cycle can run through a package's `__init__`.
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable, Mapping


def lazy_exports(package: str, table: Mapping[str, tuple[str, ...]]
                 ) -> tuple[list[str], Callable[[str], object], Callable[[], list[str]]]:
    """`__all__`, `__getattr__` and `__dir__` for `package`, from {module: names}."""
    home = {name: module for module, names in table.items() for name in names}
    if len(home) != sum(len(names) for names in table.values()):
        raise ValueError(f"{package}: a name is exported from two modules")

    def __getattr__(name: str) -> object:
        module = home.get(name)
        if module is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(f"{package}.{module}"), name)
        setattr(sys.modules[package], name, value)  # the next lookup is a plain attribute
        return value

    def __dir__() -> list[str]:
        return sorted(set(vars(sys.modules[package])) | set(home))

    return sorted(home), __getattr__, __dir__
