"""The one exception the SCL package raises for bad input: it carries where the problem is
(file, line, element) so the command line can print one precise line instead of a traceback."""

from __future__ import annotations

from ied.errors import UsageError


class SclError(UsageError, ValueError):
    """A file that cannot be read, or a reference in it that cannot be resolved (exit 2)."""

    def __init__(
        self, message: str, *, file: str | None = None, line: int | None = None,
        element: str | None = None,
    ) -> None:
        super().__init__(message)
        self.message = message
        self.file = file
        self.line = line
        self.element = element

    def __str__(self) -> str:
        where = ":".join(str(part) for part in (self.file, self.line) if part is not None)
        what = f"<{self.element}> " if self.element else ""
        return f"{where}: {what}{self.message}" if where else f"{what}{self.message}"


class ConfigError(UsageError, ValueError):
    """A grid description or settings file the generator cannot turn into SCL (exit 2)."""
