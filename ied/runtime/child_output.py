"""Waiting for what a child process says: a readiness line ("listening on", {"event":
"ready"}), JSON records, an event in its log. The parent waits on the child's own words
instead of sleeping, and a silent or dead child fails within a bounded time, with the last
lines it did say.

Two sources, one way of reading: `LineReader` takes a child's stdout or stderr pipe and
sleeps in poll() until bytes arrive; `LogFollower` takes the log file a child writes. Both
read only what is new since the last read, and keep a part line until its newline comes.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import select
import subprocess
import time
from collections import deque
from collections.abc import Callable
from pathlib import Path
from typing import IO, Any

from ied.errors import LinkFailure

FILE_POLL_INTERVAL = 0.005  # seconds between looks at a log file that has not grown
_CHUNK = 65536


class ProcessLineError(LinkFailure, RuntimeError):
    """The expected line did not come in time, or the stream ended first: a process of a
    lab or a bench that failed (exit 3)."""


class _LineSource:
    """Complete lines of one source, read with deadlines; a subclass says how new bytes
    arrive."""

    def __init__(self, name: str, proc: subprocess.Popen[Any] | None) -> None:
        self.name = name
        self.seen: list[str] = []  # every complete line read so far, for error messages
        self._proc = proc
        self._complete: deque[bytes] = deque()  # lines read but not asked for yet
        self._part = b""  # a line whose newline has not come yet
        self._ended = False

    def _read(self, timeout: float) -> bytes | None:
        """New bytes; b"" when no more will ever come; None when none came in `timeout` s."""
        raise NotImplementedError

    def readline(self, timeout: float) -> str:
        """The next line without its newline; ProcessLineError after `timeout` s or at the
        end of the stream. A last line without a newline counts as a line."""
        return self._line(time.monotonic() + timeout, f"no line within {timeout:g} s")

    def expect(self, wanted: Callable[[str], bool], timeout: float) -> str:
        """Skip lines until one satisfies `wanted`; return it."""
        deadline = time.monotonic() + timeout
        while True:
            line = self._line(deadline, f"no line as expected within {timeout:g} s")
            if wanted(line):
                return line

    def records(self, count: int, timeout: float,
                keep: Callable[[dict[str, Any]], bool] = lambda _: True) -> list[dict[str, Any]]:
        """The next `count` JSON object lines that `keep` accepts; other lines are skipped."""
        deadline = time.monotonic() + timeout
        out: list[dict[str, Any]] = []
        while len(out) < count:
            line = self._line(deadline, f"{len(out)} of {count} records within {timeout:g} s")
            record = parse_json_line(line)
            if record is not None and keep(record):
                out.append(record)
        return out

    def _line(self, deadline: float, silence: str) -> str:
        """The next line, read by `deadline`; `silence` says what did not come if not."""
        while not self._complete:
            if self._ended:
                raise ProcessLineError(f"{self.name} {self._how_it_ended()}; "
                                       f"last lines: {self.tail()}")
            chunk = self._read(max(0.0, deadline - time.monotonic()))
            if chunk is None:
                raise ProcessLineError(f"{self.name}: {silence}; last lines: {self.tail()}")
            *lines, self._part = (self._part + chunk).split(b"\n")
            self._complete.extend(lines)
            if not chunk:
                self._ended = True
                if self._part:  # a last line without its newline
                    self._complete.append(self._part)
                    self._part = b""
        text = self._complete.popleft().decode(errors="replace")
        self.seen.append(text)
        return text

    def _how_it_ended(self) -> str:
        code = None if self._proc is None else self._proc.poll()
        return "closed its output" if code is None else f"exited with code {code}"

    def tail(self, n: int = 5) -> list[str]:
        return self.seen[-n:]

    def so_far(self) -> str:
        """Everything read so far, the lines and any part line after them: for a caller
        that reads the rest of the stream by other means (communicate() at exit)."""
        unread = b"".join(line + b"\n" for line in self._complete) + self._part
        return "".join(f"{line}\n" for line in self.seen) + unread.decode(errors="replace")


class LineReader(_LineSource):
    """Lines of a child's stdout or stderr pipe (binary or text mode), read from the file
    descriptor, so the stream object's own buffer must not be read as well. With `proc`,
    an error at the end of the stream says the child's exit code."""

    def __init__(self, stream: IO[Any], name: str = "process",
                 proc: subprocess.Popen[Any] | None = None) -> None:
        super().__init__(name, proc)
        self._fd = stream.fileno()
        self._poll = select.poll()  # no file descriptor of its own: nothing to close
        self._poll.register(self._fd, select.POLLIN)

    def _read(self, timeout: float) -> bytes | None:
        if not self._poll.poll(math.ceil(timeout * 1000)):
            return None
        chunk = os.read(self._fd, _CHUNK)
        if not chunk and self._proc is not None:
            # The pipe ends as the child exits; reap it, so the error can say its code.
            with contextlib.suppress(subprocess.TimeoutExpired):
                self._proc.wait(timeout)
        return chunk


class LogFollower(_LineSource):
    """Lines of the log file a running child writes (its stderr redirected to a file, so a
    chatty child never blocks on a full pipe), from the file's start.

    A regular file is always readable to poll() and select(), and the standard library
    has no inotify, so no better signal of growth exists: the file is looked at every
    FILE_POLL_INTERVAL, and each look reads only what was appended. The child's exit ends
    the stream once everything it wrote before exiting has been read."""

    def __init__(self, path: Path, proc: subprocess.Popen[Any], name: str | None = None) -> None:
        super().__init__(name or path.stem, proc)
        self._path = path
        self._offset = 0

    def _read(self, timeout: float) -> bytes | None:
        assert self._proc is not None
        deadline = time.monotonic() + timeout
        while True:
            exited = self._proc.poll() is not None  # first: what it wrote is then all there
            chunk = self._appended()
            if chunk or exited:
                return chunk
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                return None
            time.sleep(min(FILE_POLL_INTERVAL, remaining))

    def _appended(self) -> bytes:
        try:
            with self._path.open("rb") as f:
                f.seek(self._offset)
                chunk = f.read(_CHUNK)
        except FileNotFoundError:
            return b""  # not created yet
        self._offset += len(chunk)
        return chunk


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
    line of a peer, the structlog "listening" line of `ied subscribe`, a daemon's "relay
    running" in its log)."""
    def wanted(line: str) -> bool:
        record = parse_json_line(line)
        return record is not None and record.get("event") == name
    return wanted
