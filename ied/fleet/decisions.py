"""What a fleet run decided, from its IEDs' logs: each relay's first trip and the breakers
the grid opened. The report holds it against the scenario's expectation, an impaired run's
report against the same scenario unimpaired."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from ied.runtime.log_events import BREAKER_OPEN, FAULT_INCEPTION

Log = list[dict[str, Any]]


def fault_inception(grid_log: Log) -> dict[str, Any] | None:
    """The grid's "fault inception" record: its model time is the reports' time origin."""
    return next((r for r in grid_log if r.get("event") == FAULT_INCEPTION), None)


def first_trips(logs: Mapping[str, Log], grid_name: str) -> dict[str, dict[str, Any]]:
    """Each relay's first Trip record, for the relays that tripped."""
    trips = {}
    for name, records in logs.items():
        trip = next((r for r in records if r.get("decision") == "Trip"), None)
        if name != grid_name and trip is not None:
            trips[name] = trip
    return trips


def outcome(logs: Mapping[str, Log], grid_name: str) -> tuple[dict[str, int], frozenset[str]]:
    """Each relay's first trip rule (from its log) and the breakers the grid opened."""
    trips = {name: int(trip["rule"]) for name, trip in first_trips(logs, grid_name).items()}
    opened = frozenset(r["relay"] for r in logs[grid_name] if r.get("event") == BREAKER_OPEN)
    return trips, opened
