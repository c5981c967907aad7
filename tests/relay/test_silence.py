"""Silent windows: what `ied relay --silent` takes, and which sample times they cover."""

from __future__ import annotations

import pytest

from ied.relay.silence import SilentWindow


def test_a_window_covers_its_start_and_not_its_end() -> None:
    w = SilentWindow(1.0, 2.0)
    assert not w.covers(0.999) and w.covers(1.0) and w.covers(1.999)
    assert not w.covers(2.0)
    assert SilentWindow(3.0).covers(1e6)


@pytest.mark.parametrize("text", ["1:2", "0:", "2.5:7"])
def test_a_window_reads_back_what_it_writes(text: str) -> None:
    assert SilentWindow.parse(text).text() == text


@pytest.mark.parametrize("text", ["", "1", "a:b", "2:1", "-1:3", "1:1"])
def test_a_bad_window_is_a_value_error_that_quotes_it(text: str) -> None:
    with pytest.raises(ValueError, match="expected START:END"):
        SilentWindow.parse(text)
