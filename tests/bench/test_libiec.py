"""libiec61850's parse entry through ctypes: it accepts our frames, filters like a subscriber,
and an observer reads VLAN fields with the library's known bit-mask bug."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ied.bench import libiec
from ied.bench.codec import APPID, DST, SRC, bench_frame, bench_pdu
from ied.goose.pdu import encode_frame

pytestmark = pytest.mark.interop
pytest.importorskip("pyiec61850.pyiec61850", reason="pyiec61850-ng not installed")


def test_subscriber_takes_its_stream_only() -> None:
    pdu = bench_pdu().with_state(9, 4)
    with libiec.LibiecParser(pdu.gocb_ref, APPID) as parser:
        parser.parse(encode_frame(pdu, DST, SRC, APPID + 1))  # other APPID: ignored
        assert parser.view().st_num == 0
        parser.parse(encode_frame(pdu, DST, SRC, APPID))
        view = parser.view()
        assert (view.st_num, view.sq_num, view.appid) == (9, 4, APPID)
        assert view.valid and view.parse_error == 0
        assert not view.vlan_set  # only observers record the tag


@given(vid=st.integers(0, 0xFFF), priority=st.integers(0, 7))
def test_observer_reads_vlan_as_libiec_vlan_reading_says(vid: int, priority: int) -> None:
    frame = encode_frame(bench_pdu(), DST, SRC, APPID, vlan_id=vid, vlan_priority=priority)
    with libiec.LibiecParser() as observer:
        observer.parse(frame)
        view = observer.view()
    assert view.vlan_set and view.st_num == 1
    assert (view.vlan_id, view.vlan_priority) == libiec.libiec_vlan_reading(priority << 13 | vid)


def test_vlan_reading_is_right_only_where_the_bug_does_not_bite() -> None:
    assert libiec.libiec_vlan_reading(4 << 13 | 5) == (5, 0)  # priority lost
    assert libiec.libiec_vlan_reading(0 << 13 | 0x105) == (0x105, 1)
    assert libiec.libiec_vlan_reading(0x905) == (0x105, 1)  # VID bit 11 lost


def test_untagged_bench_frame_parses() -> None:
    with libiec.LibiecParser() as observer:
        observer.parse(bench_frame())
        assert observer.view().st_num == 1 and not observer.view().vlan_set
