"""settle_heap hides the start-up heap from the collector but keeps collecting new cycles."""

from __future__ import annotations

import gc
import weakref
from collections.abc import Iterator

import pytest

from ied.runtime.heap import settle_heap


@pytest.fixture
def frozen() -> Iterator[None]:
    yield
    gc.unfreeze()


class _Node:
    def __init__(self) -> None:
        self.me = self


def test_start_up_objects_leave_the_collectors_view(frozen: None) -> None:
    start_up = [_Node() for _ in range(100)]
    settle_heap()
    assert gc.get_freeze_count() >= len(start_up)
    tracked = {id(o) for o in gc.get_objects()}
    assert not any(id(o) in tracked for o in start_up)


def test_a_cycle_made_after_settling_is_still_freed(frozen: None) -> None:
    settle_heap()
    assert gc.isenabled()
    ref = weakref.ref(_Node())
    gc.collect()
    assert ref() is None
