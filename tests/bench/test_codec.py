"""The codec bench: its frame is the 121-byte one the figures claim, open61850 encodes the
very same bytes, and a quick run yields sane, self-consistent figures (no timing targets
asserted: the machine decides those)."""

from __future__ import annotations

from dataclasses import replace

from ied.bench import codec
from ied.goose.pdu import decode_frame


def test_bench_frame_is_121_bytes_and_round_trips() -> None:
    frame = codec.bench_frame()
    assert len(frame) == codec.FRAME_LEN == 121
    decoded = decode_frame(frame)
    assert decoded.pdu == replace(codec.bench_pdu(), num_dat_set_entries=2)
    assert (decoded.header.dst, decoded.header.src, decoded.header.appid) == (
        codec.DST, codec.SRC, codec.APPID)
    assert decoded.header.vlan_id is None


def test_open61850_encodes_the_same_frame() -> None:
    encode, decode = codec._open61850()
    assert encode() == codec.bench_frame()
    _, pdu = decode(codec.bench_frame())
    assert (pdu.gocb_ref, pdu.st_num, pdu.num_dat_set_entries) == (
        codec.bench_pdu().gocb_ref, 1, 2)


def test_quick_run_gives_consistent_figures() -> None:
    figures = {f.name: f for f in codec.run(quick=True)}
    measured = [f for f in figures.values() if f.value is not None]
    assert {"GOOSE encode, 121-byte frame", "GOOSE decode, 121-byte frame",
            "libiec61850 C parse (floor)"} <= {f.name for f in measured}
    for f in measured:
        assert f.value >= 0 and f.unit == "us/frame" and f.reference
        if f.target:
            assert f.ratio == f.reference_value / f.value
            wanted = float(f.target.split()[1].rstrip("x"))
            assert f.met == (f.ratio >= wanted)
    for f in figures.values():
        if f.value is None:
            assert f.detail.startswith("not measured:") and f.met is None
