"""The groups added for blind conditions: as few floors as possible sit far below their
pickup, and a low floor far from the others keeps a group of its own."""

from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

from ied.protection.groups import blind_pickups


def test_a_low_floor_is_not_set_with_the_many_high_ones() -> None:
    floors = [50.0, 52.27, 67.65, 255.61, 844.05, 900.0, 966.39, 1100.27]
    assert blind_pickups(floors, 4) == [52.27, 67.65, 255.61, 1100.27]


def test_as_many_groups_as_floors_set_each_at_its_own() -> None:
    assert blind_pickups([1.0, 2.0, 3.0], 5) == [1.0, 2.0, 3.0]
    assert blind_pickups([], 5) == []


@given(st.lists(st.floats(1.0, 5000.0), min_size=1, max_size=40, unique=True),
       st.integers(1, 6))
def test_every_floor_has_a_pickup_at_or_above_it_within_the_count(
        floors: list[float], most: int) -> None:
    floors.sort()
    pickups = blind_pickups(floors, most)
    assert 1 <= len(pickups) <= most and pickups == sorted(pickups)
    assert pickups[-1] == floors[-1] and set(pickups) <= set(floors)
    assert all(any(p >= f for p in pickups) for f in floors)
