"""The impairment model: seeded, so reproducible; a message's fate its own, whatever came
before it; rates close to the spec over many frames; reordering that reorders; delays within
their bounds; jitter alone keeps the order."""

from __future__ import annotations

from dataclasses import replace

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ied.data import Data, UtcTime
from ied.goose import pdu as goose
from ied.link.impairment import Impairment, ImpairmentSpec, message_key, parse_spec
from ied.sv import pdu as sv
from tests.golden import G1_PDU

FRAMES = 20_000


def run(model: Impairment, times: list[float]) -> list[tuple[float, bytes]]:
    """Offer frame i at times[i] (frame bytes name their index) and collect what leaves, with
    the time it left, draining at every offer and at every deadline in between."""
    out: list[tuple[float, bytes]] = []
    for i, t in enumerate(times):
        while model.next_deadline() <= t:
            at = model.next_deadline()
            out += [(at, f) for f in model.due(at)]
        model.offer(i.to_bytes(4, "big"), t)
        out += [(t, f) for f in model.due(t)]
    while model.next_deadline() < float("inf"):
        at = model.next_deadline()
        out += [(at, f) for f in model.due(at)]
    return out


def index(frame: bytes) -> int:
    return int.from_bytes(frame, "big")


def every_ms(n: int) -> list[float]:
    return [i / 1000 for i in range(n)]


def test_the_same_seed_gives_the_same_fates_and_another_seed_others() -> None:
    spec = parse_spec("loss=20%,duplicate=5%,reorder=25%,jitter_ms=5")
    times = every_ms(2000)
    first = run(Impairment(spec, "7/R12/to-host"), times)
    assert run(Impairment(spec, "7/R12/to-host"), times) == first
    assert run(Impairment(spec, "7/R12/from-host"), times) != first


def status(sq_num: int, tripped: bool, st_num: int = 1, seconds: int = 0) -> bytes:
    pdu = replace(G1_PDU, st_num=st_num, sq_num=sq_num, t=UtcTime(1_600_000_000 + seconds, 0, 0),
                  all_data=(Data("boolean", tripped),), num_dat_set_entries=None)
    return goose.encode_frame(pdu, bytes.fromhex("010ccd010001"), bytes(6), 0x1001, 10)


def fates(model: Impairment, frames: list[bytes]) -> dict[bytes, list[float]]:
    """How long each frame's copies waited (no copy: lost), offered one per ms and drained
    at every offer and deadline."""
    left: dict[bytes, list[float]] = {f: [] for f in frames}
    offered = dict(zip(frames, every_ms(len(frames)), strict=True))

    def leave(at: float) -> None:
        for f in model.due(at):
            left[f].append(round(at - offered[f], 9))

    for f, t in offered.items():
        while model.next_deadline() <= t:
            leave(model.next_deadline())
        model.offer(f, t)
        leave(t)
    while model.next_deadline() < float("inf"):
        leave(model.next_deadline())
    return left


def test_a_message_meets_the_same_fate_whatever_came_before_it() -> None:
    """Run to run a relay's stNum and t differ (it counted other health changes, its clock
    is the host's) and a heartbeat more or less comes before a trip: the same copies of the
    trip are lost and doubled. (How long one waits also depends on the copy ahead of it,
    which jitter never lets it pass.)"""
    spec = parse_spec("loss=30%,duplicate=10%,reorder=25%,jitter_ms=5")
    trip = [status(sq, True) for sq in range(8)]
    late_trip = [status(sq, True, st_num=9, seconds=3) for sq in range(8)]
    heartbeats = [status(sq, False) for sq in range(40)]
    first = fates(Impairment(spec, "1/GRID/to-host"), heartbeats[:10] + trip)
    again = fates(Impairment(spec, "1/GRID/to-host"), heartbeats[:23] + late_trip)
    copies = [len(first[f]) for f in trip]
    assert [len(again[f]) for f in late_trip] == copies
    assert 0 in copies and 1 in copies  # some lost, some not
    other_seed = fates(Impairment(spec, "2/GRID/to-host"), heartbeats[:10] + trip)
    assert [len(other_seed[f]) for f in trip] != copies


def test_a_message_offered_again_has_a_draw_of_its_own() -> None:
    model = Impairment(ImpairmentSpec(loss=0.5), seed=3)
    frame = status(0, True)
    for n in range(400):
        model.offer(frame, n / 1000)
    assert 150 < model.counters.lost < 250


def test_the_key_of_a_message_leaves_out_what_the_clock_and_the_life_decide() -> None:
    assert message_key(status(4, True)) == message_key(status(4, True, st_num=7, seconds=9))
    assert message_key(status(4, True)) != message_key(status(5, True))
    assert message_key(status(4, True)) != message_key(status(4, False))
    asdu = sv.SvAsdu("MU01", 17, 1, 2, ((100, 0),))
    sample = sv.encode_frame((asdu,), bytes.fromhex("010ccd040001"), bytes(6), 0x4000)
    assert message_key(sample) == "sv MU01 17"
    assert message_key(b"\x01" * 30) == (b"\x01" * 30).hex()  # not a message it knows


def test_loss_and_duplication_rates_are_close_to_the_spec() -> None:
    model = Impairment(ImpairmentSpec(loss=0.2, duplicate=0.05), seed=1)
    out = run(model, every_ms(FRAMES))
    c = model.counters
    assert c.offered == FRAMES
    assert c.lost / FRAMES == pytest.approx(0.2, abs=0.01)
    assert c.duplicated / (FRAMES - c.lost) == pytest.approx(0.05, abs=0.006)
    assert len(out) == FRAMES - c.lost + c.duplicated
    seen = [index(f) for _, f in out]
    assert len(set(seen)) == FRAMES - c.lost  # the lost ones are the ones missing
    assert len(seen) - len(set(seen)) == c.duplicated


def test_no_impairment_passes_every_frame_at_once_in_order() -> None:
    model = Impairment(ImpairmentSpec(), seed=3)
    times = every_ms(500)
    assert run(model, times) == [(t, i.to_bytes(4, "big")) for i, t in enumerate(times)]
    assert model.counters.delayed == model.counters.reordered == 0


@settings(max_examples=50, deadline=None)
@given(seed=st.integers(0, 2**32), delay=st.floats(0, 10), jitter=st.floats(0, 5),
       gaps=st.lists(st.floats(0, 0.01), min_size=1, max_size=200))
def test_jitter_alone_delays_within_bounds_and_keeps_the_order(
        seed: int, delay: float, jitter: float, gaps: list[float]) -> None:
    model = Impairment(ImpairmentSpec(delay_ms=delay, jitter_ms=jitter), seed)
    times, t = [], 0.0
    for gap in gaps:
        t += gap
        times.append(t)
    out = run(model, times)
    assert [index(f) for _, f in out] == list(range(len(times)))
    for at, frame in out:
        waited_ms = (at - times[index(frame)]) * 1000
        # at least its own delay; more only where it queued behind an earlier frame
        assert waited_ms >= delay - 1e-6
    # FIFO holding adds at most the previous frame's jitter lead, never beyond delay + jitter
    assert model.counters.delay_ms_max <= delay + jitter + 1e-6


def test_reordering_sends_frames_ahead_of_earlier_ones_only_when_it_says_so() -> None:
    spec = ImpairmentSpec(reorder=0.25, jitter_ms=5, delay_ms=1)
    model = Impairment(spec, seed=11)
    out = run(model, every_ms(FRAMES))
    order = [index(f) for _, f in out]
    assert model.counters.reordered > 0
    assert _overtakers(order) == model.counters.reordered
    # every frame picked overtakes here (1 ms apart, delayed 1-6 ms): about a quarter
    assert model.counters.reordered / FRAMES == pytest.approx(0.25, abs=0.02)


def _overtakers(order: list[int]) -> int:
    """Frames that left while some frame offered before them had not left yet."""
    pending: set[int] = set()
    count = 0
    next_offered = 0
    for n in order:
        while next_offered <= n:
            pending.add(next_offered)
            next_offered += 1
        pending.discard(n)
        if any(p < n for p in pending):
            count += 1
    return count


def test_a_frame_with_nothing_queued_overtakes_nothing() -> None:
    model = Impairment(ImpairmentSpec(reorder=1.0, jitter_ms=5), seed=5)
    run(model, [i * 1.0 for i in range(100)])  # a second apart: the queue is always empty
    assert model.counters.reordered == 0


@pytest.mark.parametrize("text, message", [
    ("loss=1.5", "loss=1.5"), ("loss=120%", "loss=1.2"), ("jitter_ms=-1", "negative"),
    ("direction=up", "direction=up"), ("colour=red", "use key=value"), ("loss", "use key"),
    ("sv=maybe", "not a value for sv"), ("loss=x", "not a value for loss")])
def test_bad_specs_are_refused_with_the_reason(text: str, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        parse_spec(text)


def test_a_spec_reads_back_from_its_text() -> None:
    spec = parse_spec("loss=20%, duplicate=0.05, reorder=25%, jitter_ms=5, sv=1, "
                      "direction=to-host")
    assert spec == ImpairmentSpec(loss=0.2, duplicate=0.05, reorder=0.25, jitter_ms=5,
                                  sv=True, direction="to-host")
    assert parse_spec(spec.text()) == spec
    assert ImpairmentSpec().text() == "none"
