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


def test_an_origin_long_past_is_taken_at_the_next_sample_not_a_wrap_later() -> None:
    """A relay just restarted hears a retransmission of a status made 0.6 s before: its
    origin must not wrap to 0.4 s in the future."""
    inbox = NeighbourInbox()
    put(inbox, "R21", True, 5000, ((5000 - 600) % RATE, 1))
    assert inbox.late == 1
    assert inbox.take(5001) == [("R21", True)]


@given(order=st.permutations(["R21", "R23", "R24", "R25"]))
def test_statuses_due_at_one_sample_come_out_by_neighbour_whatever_the_order_heard(
        order: list[str]) -> None:
    """The machine must not see the order the scheduler ran the neighbours in; one
    neighbour's own statuses keep theirs (its pickup, then its drop)."""
    inbox = NeighbourInbox()
    for name in order:
        put(inbox, name, True, 5000, (0, 1))
    put(inbox, order[0], False, 5000, (0, 1))
    taken = inbox.take(5001)
    assert [name for name, _ in taken] == sorted(name for name, _ in taken)
    assert [picked for name, picked in taken if name == order[0]] == [True, False]
    assert len(taken) == 5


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
