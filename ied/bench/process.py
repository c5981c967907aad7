"""Reading a child process's line protocol with deadlines: readiness lines ("listening",
{"event": "ready"}) and JSON records, so the parent waits on what the child says instead of
sleeping, and a silent or dead child fails within a bounded time."""

from __future__ import annotations

import json
import os
import selectors
import time
from collections.abc import Callable
from typing import IO, Any

from ied.errors import LinkFailure


class ProcessLineError(LinkFailure, RuntimeError):
    """The expected line did not come in time, or the stream ended first: a peer process of
    a lab that failed, as a BenchError (exit 3)."""


class LineReader:
    """Lines of a child's stdout or stderr pipe (binary or text mode), read unbuffered."""

    def __init__(self, stream: IO[Any], name: str = "process") -> None:
        self.name = name
        self.seen: list[str] = []  # every complete line read so far, for error messages
        self._fd = stream.fileno()
        self._buffer = b""
        self._eof = False
        self._selector = selectors.DefaultSelector()
        self._selector.register(self._fd, selectors.EVENT_READ)

    def readline(self, timeout: float) -> str:
        """The next line without its newline; ProcessLineError after `timeout` s or at EOF."""
        deadline = time.monotonic() + timeout
        while b"\n" not in self._buffer:
            remaining = deadline - time.monotonic()
            if self._eof:
                raise ProcessLineError(f"{self.name} closed its output; last lines: {self.tail()}")
            if remaining <= 0 or not self._selector.select(remaining):
                raise ProcessLineError(f"{self.name}: no line within {timeout:g} s; "
                                       f"last lines: {self.tail()}")
            chunk = os.read(self._fd, 65536)
            self._eof = not chunk
            self._buffer += chunk
        line, self._buffer = self._buffer.split(b"\n", 1)
        text = line.decode(errors="replace")
        self.seen.append(text)
        return text

    def expect(self, wanted: Callable[[str], bool], timeout: float) -> str:
        """Skip lines until one satisfies `wanted`; return it."""
        deadline = time.monotonic() + timeout
        while True:
            line = self.readline(max(0.0, deadline - time.monotonic()))
            if wanted(line):
                return line

    def records(self, count: int, timeout: float,
                keep: Callable[[dict[str, Any]], bool] = lambda _: True) -> list[dict[str, Any]]:
        """The next `count` JSON object lines that `keep` accepts; other lines are skipped."""
        deadline = time.monotonic() + timeout
        out: list[dict[str, Any]] = []
        while len(out) < count:
            line = self.readline(max(0.0, deadline - time.monotonic()))
            record = parse_json_line(line)
            if record is not None and keep(record):
                out.append(record)
        return out

    def tail(self, n: int = 5) -> list[str]:
        return self.seen[-n:]

    def close(self) -> None:
        self._selector.close()


def parse_json_line(line: str) -> dict[str, Any] | None:
    """The JSON object on a line, or None for anything else (a warning a library printed)."""
    if not line.startswith("{"):
        return None
    try:
        record = json.loads(line)
    except json.JSONDecodeError:
        return None
    return record if isinstance(record, dict) else None


def has_event(name: str) -> Callable[[str], bool]:
    """A predicate for `expect`: the line is a JSON record whose "event" is `name` (the ready
    line of a peer, the structlog "listening" line of `ied subscribe`)."""
    def wanted(line: str) -> bool:
        record = parse_json_line(line)
        return record is not None and record.get("event") == name
    return wanted
