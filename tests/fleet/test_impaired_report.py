"""The impaired-network part of the report: operations read from the logs on the time axis
from inception, the verdict on decisions, and each operation's cost."""

from __future__ import annotations

from ied.fleet.impaired import ImpairmentPlan
from ied.fleet.impaired_report import (
    Operation,
    comparison_lines,
    operations,
    same_decisions,
    stage_lines,
)
from ied.fleet.run import ImpairedRun
from ied.link.impairment import ImpairmentCounters, ImpairmentSpec


def logs(trip_s: float, open_s: float, rule: int = 1) -> dict[str, list[dict[str, object]]]:
    return {
        "GRID": [{"event": "fault inception", "model_time_s": 0.1},
                 {"event": "breaker open", "relay": "R12", "model_time_s": open_s}],
        "R12": [{"decision": "Pickup", "time": 0.105},
                {"decision": "Trip", "rule": rule, "time": trip_s}],
        "R21": [{"decision": "Pickup", "time": 0.106}],
    }


def test_operations_are_first_trips_and_openings_from_inception() -> None:
    ops = operations(logs(0.112, 0.136), "GRID")
    assert set(ops) == {"R12"}
    assert ops["R12"].rule == 1
    assert abs(ops["R12"].trip_ms - 12.0) < 1e-9 and abs(ops["R12"].open_ms - 36.0) < 1e-9


def test_decisions_are_the_same_only_with_the_same_rules_and_breakers() -> None:
    base = {"R12": Operation(1, 12.0, 36.0)}
    assert same_decisions({"R12": Operation(1, 15.0, 40.0)}, base)
    assert not same_decisions({"R12": Operation(3, 12.0, 36.0)}, base)
    assert not same_decisions({"R12": Operation(1, 12.0, None)}, base)
    assert not same_decisions({**base, "R21": Operation(1, 12.0, 36.0)}, base)


def test_the_comparison_gives_each_operation_its_cost() -> None:
    lines = comparison_lines(operations(logs(0.115, 0.140), "GRID"),
                             operations(logs(0.112, 0.136), "GRID"))
    assert "**Same decisions**" in lines[2]
    assert "| R12 | 1 / 1 | 12.00 | 15.00 | +3.00 | 36.00 | 40.00 | +4.00 |" in lines
    different = comparison_lines(operations(logs(0.115, 0.140, rule=3), "GRID"),
                                 operations(logs(0.112, 0.136), "GRID"))
    assert "**DIFFERENT decisions**" in different[2]


def test_the_subscribers_counts_stand_beside_the_unimpaired_ones() -> None:
    counters = {"R12": {d: ImpairmentCounters(offered=10, lost=2, delayed=8, delay_ms_total=16,
                                              delay_ms_max=4.5).as_dict()
                        for d in ("to-host", "from-host")}}
    run = ImpairedRun(ImpairmentPlan(ImpairmentSpec(loss=0.2, jitter_ms=5)), ("R12",),
                      counters, 0.5)
    lines = stage_lines(run, {"rejected:duplicate": 3, "stale:tal-expired": 2},
                        {"stale:tal-expired": 1})
    assert "| all, to-host | 10 | 2 | 0 | 0 | 8 | 2.00 | 4.50 |" in lines
    assert "| rejected:duplicate | 0 | 3 |" in lines
    assert "| stale:tal-expired | 1 | 2 |" in lines
    assert any("GOOSE only" in line for line in lines)
