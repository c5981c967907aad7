"""structlog set-up for every process: JSON lines when stderr is not a terminal, readable
console lines when it is; ISO 8601 UTC timestamps on every record.

`DeferredRecords` holds a daemon's records back for a moment, so that writing them never
delays the frames of the same input: a relay sends its trip first and reports it after, as
a relay's event recorder does. Each record keeps the time it was made; one at a level the
logger leaves out is not even kept (a flood's rejected frames are debug records).
"""

from __future__ import annotations

import logging
import sys
import time
from collections.abc import Callable
from functools import cache
from typing import Any

import structlog

_stamper = structlog.processors.TimeStamper(fmt="iso", utc=True)


def _stamp_unless_stamped(logger: Any, name: str, event: dict[str, Any]) -> dict[str, Any]:
    """The time of the record; a deferred record brings the time it was made."""
    return event if "timestamp" in event else _stamper(logger, name, event)


def timestamp() -> str:
    """Now, formatted as every record's `timestamp`."""
    return str(_stamper(None, "", {})["timestamp"])


def configure(level: str = "info", json: bool | None = None) -> None:
    as_json = not sys.stderr.isatty() if json is None else json
    renderer: structlog.typing.Processor = (
        structlog.processors.JSONRenderer() if as_json else structlog.dev.ConsoleRenderer()
    )
    structlog.configure(
        processors=[
            structlog.contextvars.merge_contextvars,
            structlog.processors.add_log_level,
            _stamp_unless_stamped,
            renderer,
        ],
        wrapper_class=structlog.make_filtering_bound_logger(
            logging.getLevelNamesMapping()[level.upper()]
        ),
        logger_factory=structlog.PrintLoggerFactory(file=sys.stderr),
        cache_logger_on_first_use=True,
    )


def get_logger(**bindings: object) -> structlog.typing.FilteringBoundLogger:
    return structlog.get_logger(**bindings)


class DeferredRecords:
    """Records written `delay` seconds after the first one waiting (a loop timer calls
    `flush` at `next_deadline`), in the order they were made; `flush()` at shutdown writes
    what is left, so nothing is lost."""

    def __init__(self, log: structlog.typing.FilteringBoundLogger, delay: float = 0.002,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self._log = log
        self._delay = delay
        self._clock = clock
        self._pending: list[tuple[str, str, str, Callable[[], dict[str, Any]]]] = []
        self._deadline = float("inf")
        levels = logging.getLevelNamesMapping()
        self._wanted: Callable[[str], bool] = cache(
            lambda level: bool(log.is_enabled_for(levels[level.upper()])))

    def add(self, level: str, event: str, fields: Callable[[], dict[str, Any]]) -> None:
        """A record whose fields are made at flush time (turning decisions into dicts is
        work too); its timestamp is taken now. Left out if the logger would leave it out."""
        if not self._wanted(level):
            return
        if not self._pending:
            self._deadline = self._clock() + self._delay
        self._pending.append((level, event, timestamp(), fields))

    def next_deadline(self) -> float:
        return self._deadline

    def flush(self, now: float | None = None) -> None:
        pending, self._pending, self._deadline = self._pending, [], float("inf")
        for level, event, stamp, fields in pending:
            getattr(self._log, level)(event, timestamp=stamp, **fields())
