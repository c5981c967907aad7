"""Deferred records: held until their deadline, written in order with the time they were
made, nothing lost at flush; and the JSON set-up keeps such a timestamp."""

from __future__ import annotations

import io
import json
from contextlib import redirect_stderr
from typing import Any

import structlog
from structlog.testing import capture_logs

from ied.runtime.logging import DeferredRecords, configure, get_logger, timestamp


class _Clock:
    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def test_records_wait_for_their_deadline_and_keep_their_order() -> None:
    clock = _Clock()
    made: list[str] = []

    def fields(n: int) -> dict[str, Any]:
        made.append(f"n{n}")
        return {"n": n}

    with capture_logs() as logs:
        records = DeferredRecords(get_logger(), delay=0.002, clock=clock)
        assert records.next_deadline() == float("inf")
        records.add("info", "decision", lambda: fields(1))
        clock.now += 0.001
        records.add("warning", "supervision", lambda: fields(2))
        assert records.next_deadline() == 100.002  # from the first record waiting
        assert logs == [] and made == []  # nothing written, nothing even formatted yet
        records.flush()
    assert [(r["event"], r["log_level"], r["n"]) for r in logs] == [
        ("decision", "info", 1), ("supervision", "warning", 2)]
    assert all(r["timestamp"].endswith("Z") for r in logs)
    assert records.next_deadline() == float("inf")


def test_a_record_below_the_loggers_level_is_not_kept() -> None:
    err = io.StringIO()
    with redirect_stderr(err):
        configure(level="info", json=True)
        try:
            records = DeferredRecords(get_logger())
            records.add("debug", "supervision", lambda: {"n": 1})
            assert records.next_deadline() == float("inf")  # nothing waits to be written
            records.add("info", "decision", lambda: {"n": 2})
            records.flush()
        finally:
            structlog.reset_defaults()
    assert [json.loads(line)["n"] for line in err.getvalue().splitlines()] == [2]


def test_the_json_record_carries_the_time_it_was_made() -> None:
    err = io.StringIO()
    with redirect_stderr(err):
        configure(json=True)
        try:
            records = DeferredRecords(get_logger(ied="R12"))
            made = timestamp()
            records.add("info", "decision", lambda: {"rule": 1})
            records.flush()
            get_logger().info("plain")
        finally:
            structlog.reset_defaults()
    deferred, plain = (json.loads(line) for line in err.getvalue().splitlines())
    assert deferred["event"] == "decision" and deferred["ied"] == "R12" and deferred["rule"] == 1
    assert made <= deferred["timestamp"] <= plain["timestamp"]
    assert plain["timestamp"].endswith("Z")
