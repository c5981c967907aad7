"""The records the report reads: a decision's fields as JSON takes them (the rule a number,
the grid condition a mapping), a supervision event's, and the grid's typed events under
their names."""

from __future__ import annotations

import json

from ied.protection.events import GroupChange, Rule, Trip
from ied.protection.groups import GridCondition
from ied.runtime.log_events import (
    BREAKER_OPEN,
    FAULT_INCEPTION,
    TRIP_RECEIVED,
    BreakerOpen,
    FaultInception,
    TripReceived,
    decision_record,
    supervision_record,
)
from ied.supervision import WireEvent


def test_a_trip_record_names_its_type_and_carries_the_rule_as_a_number() -> None:
    record = decision_record(Trip(0.112, Rule.OPPOSITE_ADJACENT, 2500.0, 1, ("R21",)))
    assert json.loads(json.dumps(record)) == {
        "decision": "Trip", "time": 0.112, "rule": 1, "current": 2500.0, "group": 1,
        "neighbours": ["R21"]}
    assert type(record["rule"]) is int


def test_a_group_change_record_carries_the_condition_as_the_condition_writes_itself() -> None:
    condition = GridCondition.of({"L12"}, set())
    record = decision_record(GroupChange(0.5, 1, 2, condition))
    assert record["decision"] == "GroupChange"
    assert record["condition"] == condition.to_dict()


def test_a_supervision_record_leaves_out_the_frame() -> None:
    event = WireEvent("rejected", "duplicate", "R21/LLN0$GO$gcbStatus", 1.0, "", object())
    assert supervision_record(event) == {"kind": "rejected", "reason": "duplicate",
                                         "stream": "R21/LLN0$GO$gcbStatus", "detail": None}


def test_the_grid_events_are_logged_under_their_names_with_their_fields() -> None:
    records = [e.record() for e in (FaultInception(0.1, "pole-pole fault on L12"),
                                    TripReceived(0.112, "R12", 0.136),
                                    BreakerOpen(0.136, "R12"))]
    assert [(r.level, r.event) for r in records] == [
        ("info", FAULT_INCEPTION), ("info", TRIP_RECEIVED), ("info", BREAKER_OPEN)]
    assert records[1].fields() == {"model_time_s": 0.112, "relay": "R12", "opens_at_s": 0.136}
