"""`ied bench flood` floods a live R12 and reports what it sent, what R12 took and its kernel
dropped, R12's CPU and memory, and whether its merging unit's stream survived."""

from __future__ import annotations

import pytest

from ied.bench import flood

pytestmark = [pytest.mark.netns]


def test_a_short_flood_is_accounted_for_frame_by_frame(lab_tools: None) -> None:
    done = flood.measure(1.0, progress=lambda _: None)
    assert done.sent > 0 and done.taken > 0
    assert done.taken + done.dropped >= done.sent  # every flood frame rejected or dropped
    # Unpaced, a merging unit the host holds up 50 ms is lost whatever R12 does, so only
    # what is R12's is required: its SV ring dropped nothing.
    assert done.samples > 0 and done.sv_dropped == 0
    figures = flood.figures(done)
    assert [f.name for f in figures] == list(flood.NAMES)
    assert all(f.value is not None for f in figures)
    assert [f.met for f in figures[3:5]] == [True, True]  # CPU, memory
