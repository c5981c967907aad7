"""The impaired-network part of the report: operations read from the logs on the time axis
from inception, the verdict on decisions, and each operation's cost."""

from __future__ import annotations

from ied.fleet.impaired import ImpairmentPlan
from ied.fleet.impaired_report import comparison_lines, operations, same_decisions, stage_lines
from ied.fleet.run import ImpairedRun
from ied.link.impairment import ImpairmentCounters, ImpairmentSpec


def logs(trip_s: float, open_s: float | None, rule: int = 1
         ) -> dict[str, list[dict[str, object]]]:
    opening = [] if open_s is None else [
        {"event": "breaker open", "relay": "R12", "model_time_s": open_s}]
    return {
        "GRID": [{"event": "fault inception", "model_time_s": 0.1}, *opening],
        "R12": [{"decision": "Pickup", "time": 0.105},
                {"decision": "Trip", "rule": rule, "time": trip_s}],
        "R21": [{"decision": "Pickup", "time": 0.106}],
    }


def test_operations_are_first_trips_and_openings_from_inception() -> None:
    ops = operations(logs(0.112, 0.136), "GRID", 0.1)
    assert set(ops) == {"R12"}
    assert ops["R12"].rule == 1
    assert abs(ops["R12"].trip_ms - 12.0) < 1e-9 and abs(ops["R12"].open_ms - 36.0) < 1e-9


def test_decisions_are_the_same_only_with_the_same_rules_and_breakers() -> None:
    base = logs(0.112, 0.136)
    assert same_decisions(logs(0.115, 0.140), base, "GRID")
    assert not same_decisions(logs(0.112, 0.136, rule=3), base, "GRID")
    assert not same_decisions(logs(0.112, None), base, "GRID")
    also_r21 = {**base, "R21": [{"decision": "Trip", "rule": 1, "time": 0.112}]}
    assert not same_decisions(also_r21, base, "GRID")


def test_the_comparison_gives_each_operation_its_cost() -> None:
    impaired, unimpaired = logs(0.115, 0.140), logs(0.112, 0.136)
    lines = comparison_lines(operations(impaired, "GRID", 0.1),
                             operations(unimpaired, "GRID", 0.1),
                             same_decisions(impaired, unimpaired, "GRID"))
    assert "**Same decisions**" in lines[2]
    assert "| R12 | 1 / 1 | 12.00 | 15.00 | +3.00 | 36.00 | 40.00 | +4.00 |" in lines
    other_rule = logs(0.115, 0.140, rule=3)
    different = comparison_lines(operations(other_rule, "GRID", 0.1),
                                 operations(unimpaired, "GRID", 0.1),
                                 same_decisions(other_rule, unimpaired, "GRID"))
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
