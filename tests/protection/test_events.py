import dataclasses

import pytest

from ied.protection.events import Drop, Rule, Trip


def test_rules_compare_as_the_papers_numbers() -> None:
    assert [Rule.OPPOSITE_ADJACENT, Rule.DOWNSTREAM, Rule.PROTECTION_FAILURE] == [1, 2, 3]


def test_events_are_frozen_values() -> None:
    trip = Trip(0.1, Rule.DOWNSTREAM, 800.0, 1, ("R23", "R32"))
    assert trip == Trip(0.1, Rule(2), 800.0, 1, ("R23", "R32"))
    with pytest.raises(dataclasses.FrozenInstanceError):
        trip.rule = Rule.OPPOSITE_ADJACENT  # type: ignore[misc]
    assert hash(Drop(0.2, 10.0)) == hash(Drop(0.2, 10.0))
