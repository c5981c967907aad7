"""The fleet bench's real-time bound: what the CPUs allow at a given cost per model second."""

from __future__ import annotations

import pytest

from ied.bench import fleet


def test_the_real_time_factor_allowed_is_the_cpus_over_the_cost_per_model_second(
        monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(fleet.os, "cpu_count", lambda: 2)
    within = fleet._allowed("full", "at the floor", 2.05, "receivers and grid")
    beyond = fleet._allowed("full", "at the floor", 2.2, "receivers and grid")
    assert within.value == pytest.approx(2 / 2.05) and within.met is True
    assert beyond.value == pytest.approx(2 / 2.2) and beyond.met is False
    assert "2.20 CPU seconds per model second" in beyond.detail
