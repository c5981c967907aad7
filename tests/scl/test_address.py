from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ied.scl import address as addr


@given(st.binary(min_size=6, max_size=6), st.booleans())
def test_mac_round_trip_either_case(mac: bytes, lower: bool) -> None:
    text = addr.format_mac(mac)
    assert addr.parse_mac(text.lower() if lower else text) == mac
    assert text == text.upper() and len(text.split("-")) == 6


@given(st.integers(0, 0xFFFF))
def test_appid_is_four_hex_digits(appid: int) -> None:
    text = addr.format_appid(appid)
    assert len(text) == 4
    assert addr.parse_hex(text, "APPID") == appid


@given(st.integers(0, 0xFFF))
def test_vlan_id_is_three_hex_digits(vlan: int) -> None:
    text = addr.format_vlan_id(vlan)
    assert len(text) == 3
    assert addr.parse_hex(text, "VLAN-ID") == vlan


def test_hex_is_hex_as_the_standard_writes_it() -> None:
    assert addr.parse_hex("0010", "APPID") == 0x10
    assert addr.parse_hex("00a", "VLAN-ID") == 10


@pytest.mark.parametrize("text", ["0x10", "1_0", "12G4", "", " ", "-1", "+5"])
def test_hex_rejects_what_python_int_would_accept(text: str) -> None:
    with pytest.raises(ValueError, match="not hexadecimal"):
        addr.parse_hex(text, "APPID")


@pytest.mark.parametrize("text", ["01:0C:CD:01:00:01", "010CCD010001", "01-0C-CD-01-00",
                                  "01-0C-CD-01-00-0G", "01-0C-CD-01-00-001"])
def test_mac_rejects_other_forms(text: str) -> None:
    with pytest.raises(ValueError, match="MAC-Address"):
        addr.parse_mac(text)


@pytest.mark.parametrize(("text", "unit", "multiplier", "seconds"), [
    ("10", "s", "m", 0.01), ("1000", None, None, 1.0), ("2.5", None, None, 0.0025),
    ("3", "s", "", 3.0),
])
def test_duration_units(text: str, unit: str | None, multiplier: str | None,
                        seconds: float) -> None:
    assert addr.parse_duration(text, unit, multiplier) == pytest.approx(seconds)


@pytest.mark.parametrize(("text", "unit", "multiplier"), [
    ("10", "ms", None), ("10", "s", "x"), ("ten", None, None), ("-1", None, None),
    ("NaN", None, None),
])
def test_duration_rejects(text: str, unit: str | None, multiplier: str | None) -> None:
    with pytest.raises(ValueError):
        addr.parse_duration(text, unit, multiplier)


@given(st.integers(0, 10**7))
def test_ms_round_trip(ms: int) -> None:
    seconds = addr.parse_duration(str(ms), "s", "m")
    assert addr.format_ms(seconds) == str(ms)
