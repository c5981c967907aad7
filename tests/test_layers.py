"""The layering rule of docs/design.md section 2: `ied/commands/` and `ied/cli.py` parse
arguments and turn errors into exit codes, and nothing below them imports them."""

from __future__ import annotations

import ast
from pathlib import Path

import ied

PACKAGE = Path(ied.__file__).parent
COMMANDS = "ied.commands"


def _imports(path: Path) -> set[str]:
    names = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module is not None and node.level == 0:
            names.update([node.module, *(f"{node.module}.{a.name}" for a in node.names)])
    return names


def test_nothing_below_the_commands_imports_them() -> None:
    below = [path for path in PACKAGE.rglob("*.py")
             if path.relative_to(PACKAGE).parts[0] not in ("commands", "cli.py")]
    assert len(below) > 50  # the walk found the package
    offenders = {str(path.relative_to(PACKAGE)): sorted(
                     name for name in _imports(path)
                     if name == COMMANDS or name.startswith(f"{COMMANDS}."))
                 for path in below}
    assert {path: names for path, names in offenders.items() if names} == {}
