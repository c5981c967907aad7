"""`ied bench relay` runs the R12 neighbourhood of daemons and measures real decisions: a
short run gives one decision per round, each with R12's trip frame received."""

from __future__ import annotations

import pytest

from ied.bench import relay

pytestmark = [pytest.mark.netns]


def test_short_run_measures_decisions_and_echoes(lab_tools: None) -> None:
    decisions, echoes = relay.measure(rounds=50, gap=0.001, progress=lambda _: None)
    assert len(decisions) >= 50 and len(echoes) >= 50
    assert all(0 < d < relay.ANSWER_TIMEOUT * 1e6 for d in decisions)
    figures = relay.figures(decisions, echoes, 0.001)
    assert [f.name for f in figures] == list(relay.NAMES)
    assert figures[0].met is not None and figures[2].met is not None
    assert all(f.value is not None and f.reference_value for f in figures)
