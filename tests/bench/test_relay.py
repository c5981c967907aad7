"""`ied bench relay` runs the R12 neighbourhood of daemons and measures real decisions: a
short run gives one decision per round, each with R12's trip frame received."""

from __future__ import annotations

import pytest

from ied.bench import relay

pytestmark = [pytest.mark.netns]


def test_short_run_measures_decisions_echoes_and_the_floor(lab_tools: None) -> None:
    done = relay.measure(rounds=50, gap=0.001, progress=lambda _: None)
    assert len(done.decisions) >= 50 and len(done.echoes) >= 50 and len(done.floors) >= 50
    assert all(0 < d < relay.ANSWER_TIMEOUT * 1e6 for d in done.decisions + done.floors)
    figures = relay.figures(done, 0.001)
    assert [f.name for f in figures] == list(relay.NAMES + relay.FLOOR_NAMES)
    assert figures[0].met is not None and figures[2].met is not None
    assert all(f.met is None and f.target == "" for f in figures[3:])
    assert all(f.value is not None and f.reference_value for f in figures)
