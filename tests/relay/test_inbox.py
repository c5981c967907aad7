"""A neighbour's status is taken at the sample it belongs to, however late its frame came."""

from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

from ied.relay.inbox import NeighbourInbox

RATE = 1000


def put(inbox: NeighbourInbox, name: str, picked: bool, count: int,
        origin: tuple[int, int] | None) -> None:
    inbox.put(name, picked, count=count, last_smp_cnt=count % RATE, rate=RATE, origin=origin)


def test_a_status_made_on_sample_s_is_taken_lead_samples_later() -> None:
    inbox = NeighbourInbox()
    put(inbox, "R21", True, 5000, (0, 4))   # made on smpCnt 0 (count 5000), lead 4
    assert inbox.take(5003) == []
    assert inbox.take(5004) == [("R21", True)]
    assert inbox.pending == [] and inbox.late == 0


def test_heard_before_the_relay_took_the_sample_it_was_made_on() -> None:
    """Its own merging unit's frame of that sample still in the ring: still lead later."""
    inbox = NeighbourInbox()
    put(inbox, "R21", True, 4999, (0, 1))
    assert inbox.take(5000) == []
    assert inbox.take(5001) == [("R21", True)]


def test_without_an_origin_or_past_it_the_next_sample_takes_it() -> None:
    inbox = NeighbourInbox()
    put(inbox, "R21", True, 5000, None)
    put(inbox, "R23", True, 5000, (998, 1))  # due at 999, which the relay took: late
    assert inbox.late == 1
    assert inbox.take(5001) == [("R21", True), ("R23", True)]


def test_before_the_first_sample_the_first_takes_it() -> None:
    inbox = NeighbourInbox()
    inbox.put("R21", True, count=None, last_smp_cnt=None, rate=None, origin=(7, 1))
    assert inbox.take(0) == [("R21", True)]


def test_one_neighbour_s_statuses_keep_the_order_they_were_heard_in() -> None:
    """A stream gone stale (no origin) after a pickup due later does not overtake it."""
    inbox = NeighbourInbox()
    put(inbox, "R21", True, 5000, (0, 4))
    put(inbox, "R21", False, 5001, None)
    put(inbox, "R23", True, 5001, None)
    assert inbox.take(5002) == [("R23", True)]
    assert inbox.take(5004) == [("R21", True), ("R21", False)]


@given(count=st.integers(0, 10**6), made_back=st.integers(0, 3), lead=st.integers(1, 8))
def test_due_is_origin_plus_lead_across_the_smpcnt_wrap(count: int, made_back: int,
                                                        lead: int) -> None:
    """Heard at `count`, made `made_back` samples before it: due at made + lead, or at the
    next sample when that is past."""
    inbox = NeighbourInbox()
    made = count - made_back
    put(inbox, "R21", True, count, (made % RATE, lead))
    expected = max(made + lead, count + 1)
    assert inbox.take(expected - 1) == []
    assert inbox.take(expected) == [("R21", True)]
    assert inbox.late == (made + lead <= count)
