from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ied.scl.roles import format_int_addr, parse_int_addr

word = st.text(st.characters(min_codepoint=0x21, max_codepoint=0x7E, blacklist_characters=";="),
               min_size=1, max_size=10)


@given(st.dictionaries(word, word, max_size=5))
def test_int_addr_round_trip(tags: dict[str, str]) -> None:
    assert dict(parse_int_addr(format_int_addr(tags))) == tags


@pytest.mark.parametrize("text", [None, "", "Pos;CSWI1/Pos/stVal", "someRestrictedExtRef",
                                  "stVal-t", "=x"])
def test_foreign_int_addr_has_no_tags(text: str | None) -> None:
    assert parse_int_addr(text) == ()


@pytest.mark.parametrize("tags", [{"role": "a;b"}, {"ro=le": "x"}, {"": "x"}, {"k": " x"}])
def test_unwritable_tags(tags: dict[str, str]) -> None:
    with pytest.raises(ValueError, match="cannot be written"):
        format_int_addr(tags)
