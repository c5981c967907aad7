"""Where `ied` finds its configuration: the grid description, settings and scenarios
(configs/), the substation model (scl/) and the IEC 61850-6 schema (a folder with SCL.xsd).

One order for every default; the first that answers wins:
1. the command-line flag (`--config`, `--settings`, `--scl`, `--xsd`, ...), as given: a
   relative path is relative to the working directory, as any file argument is;
2. the folder an environment variable names: IED_CONFIG_DIR (configs), IED_SCL_DIR (SCL),
   IED_SCHEMA_DIR (schema). A variable that names no such folder is an error, not a reason
   to look further: the operator asked for that folder;
3. the checkout the package runs from: configs/ and scl/ beside the `ied` package;
4. package data: only the schema ships inside the package (ied/scl/schema/SCL2007B4, the
   IEC's own files under the IEC's licence, ied/scl/schema/README.md), so `ied scl validate`
   works after a plain `pip install`; configs and SCL do not, so an installed `ied` outside
   a checkout needs (1) or (2) for those; the container image sets (2).

The working directory is not searched: a command finds the same files wherever it is
started. A default that nothing answers for is a UsageError (exit 2) naming every place
searched. The schema alone is optional: without one, `ied scl validate` says so and checks
semantics only.
"""

from __future__ import annotations

import argparse
import os
from dataclasses import dataclass
from pathlib import Path

from ied.errors import UsageError

CHECKOUT = Path(__file__).resolve().parent.parent  # the folder that holds the `ied` package


@dataclass(frozen=True, slots=True)
class Folder:
    """One kind of configuration folder: its environment variable (step 2) and its place in
    a checkout (step 3)."""

    what: str          # "configs folder", for messages
    variable: str
    in_checkout: Path  # step 3, or the package data of step 4
    holds: str = ""    # a file the folder must hold to count, e.g. "SCL.xsd"

    def search(self) -> Path | None:
        """The folder the environment names, else the checkout's; None when neither has it.
        UsageError when the environment names one that is not there."""
        named = os.environ.get(self.variable)
        if named:
            if not self._usable(Path(named)):
                raise UsageError(f"{self.variable}={named}: {self._lack}")
            return Path(named)
        return self.in_checkout if self._usable(self.in_checkout) else None

    def searched(self) -> str:
        """Steps 2 to 4 in words, for saying that none of them found the folder."""
        return f"${self.variable} is not set and {self.in_checkout} {self._lack}"

    def _usable(self, path: Path) -> bool:
        return (path / self.holds).is_file() if self.holds else path.is_dir()

    @property
    def _lack(self) -> str:
        return f"holds no {self.holds}" if self.holds else "is not a folder"


CONFIGS = Folder("configs folder", "IED_CONFIG_DIR", CHECKOUT / "configs")
SCL = Folder("SCL folder", "IED_SCL_DIR", CHECKOUT / "scl")
SCHEMA = Folder("IEC 61850-6 schema folder", "IED_SCHEMA_DIR",
                Path(__file__).resolve().parent / "scl" / "schema" / "SCL2007B4",
                holds="SCL.xsd")


@dataclass(frozen=True, slots=True)
class DefaultFile:
    """A file by its name in a configuration folder, looked for when a command runs rather
    than when the parser is built, so only the command that runs needs its folder. As an
    argparse default (not a str, so argparse leaves it alone) it stays this object until
    `find_defaults` makes it a path."""

    folder: Folder
    name: str

    def find(self, flag: str = "") -> Path:
        """The file's path in the folder found now (the file itself may not exist yet: an
        output, or a file whose absence the command explains)."""
        found = self.folder.search()
        if found is None:
            hint = f"; give {flag} or set ${self.folder.variable}" if flag else ""
            raise UsageError(f"{self.name}: no {self.folder.what}: {self.folder.searched()}"
                             f"{hint}")
        return found / self.name

    def __str__(self) -> str:  # what --help shows as the default
        return f"{self.name} in the {self.folder.what}"


GRID_DESCRIPTION = DefaultFile(CONFIGS, "microgrid.yaml")
RELAY_SETTINGS = DefaultFile(CONFIGS, "settings.yaml")
PAPER_TABLES = DefaultFile(CONFIGS, "paper_tables.yaml")
MICROGRID_SCD = DefaultFile(SCL, "microgrid.scd")


def find_defaults(args: argparse.Namespace) -> None:
    """Make each DefaultFile among parsed arguments the path found now. A flag the operator
    gave is a path already and stays as given (step 1)."""
    for dest, value in list(vars(args).items()):
        if isinstance(value, DefaultFile):
            setattr(args, dest, value.find(flag="--" + dest.replace("_", "-")))
