"""Codec speed on one 121-byte GOOSE frame (Ethernet header included, untagged): our encoder
and decoder against open61850's (which must produce and read the very same bytes), scapy's
dissection, and libiec61850's C parse as the floor."""

from __future__ import annotations

from collections.abc import Callable
from datetime import UTC, datetime
from typing import Any

from ied.bench.figures import Figure, Timing, speedup, time_call
from ied.bench.libiec import LibiecParser, LibiecUnavailable
from ied.data import BitString, Data, UtcTime
from ied.goose.pdu import GoosePdu, decode_frame, encode_frame

FRAME_LEN = 121
DST = bytes.fromhex("010ccd010001")
SRC = bytes.fromhex("020000000012")
APPID = 0x0012
_T = datetime(2026, 1, 1, tzinfo=UTC)
_QUALITY = "0" * 13  # IEC 61850 Quality: 13 bits, all good


def bench_pdu() -> GoosePdu:
    """A trip message of relay R12: trip flag and its quality."""
    return GoosePdu(
        gocb_ref="R12PROT/LLN0$GO$gcbTrip", time_allowed_to_live=8,
        dat_set="R12PROT/LLN0$dsTrip", go_id="R12_Trip",
        t=UtcTime(int(_T.timestamp()), 0, 0x0A), st_num=1, sq_num=0, conf_rev=1,
        all_data=(Data("boolean", True), Data("bit-string", BitString(_QUALITY))),
    )


def bench_frame() -> bytes:
    frame = encode_frame(bench_pdu(), DST, SRC, APPID)
    if len(frame) != FRAME_LEN:
        raise AssertionError(f"the bench frame is {len(frame)} bytes, not {FRAME_LEN}")
    return frame


def _open61850() -> tuple[Callable[[], bytes], Callable[[bytes], object]]:
    """open61850's encode (of the same message) and decode, as zero-argument/one-argument
    callables; ImportError when it is not installed."""
    from open61850 import data, goose

    pdu = bench_pdu()
    theirs = goose.GoosePDU(
        gocb_ref=pdu.gocb_ref, time_allowed_to_live=pdu.time_allowed_to_live,
        dat_set=pdu.dat_set, go_id=pdu.go_id, timestamp=_T, st_num=pdu.st_num,
        sq_num=pdu.sq_num, simulation=False, conf_rev=pdu.conf_rev, nds_com=False,
        num_dat_set_entries=2, time_quality=0x0A,
        all_data=[data.BoolData(True), data.BitStringData(b"\x00\x00", unused_bits=3)],
    )
    dst, src = DST.hex(":"), SRC.hex(":")

    def encode() -> bytes:
        return goose.encode_goose_frame(theirs, dst_mac=dst, src_mac=src, app_id=APPID)

    return encode, goose.decode_goose_frame


def _scapy_dissect() -> Callable[[bytes], Any]:
    """scapy's Ether() with the project's GOOSE layers bound (ied.scapy_layers: scapy's own
    ASN.1 engine; scapy ships none); ImportError without scapy. Checked to dissect the whole
    bench frame."""
    from scapy.layers.l2 import Ether

    from ied.scapy_layers import GOOSEPDU

    probe = Ether(bench_frame())
    if len(probe[GOOSEPDU].allData) != 2 or probe[GOOSEPDU].stNum.val != 1:
        raise AssertionError("scapy did not dissect the bench frame")
    return Ether


def _skipped(name: str, reference: str, target: str, why: str) -> Figure:
    return Figure(name=name, value=None, unit="us/frame", reference=reference, target=target,
                  detail=f"not measured: {why}")


def run(quick: bool) -> list[Figure]:
    budget, repeat = (0.01, 3) if quick else (0.2, 7)
    frame = bench_frame()
    pdu = bench_pdu()
    figures: list[Figure] = []

    def timed(func: Callable[[], object]) -> Timing:
        return time_call(func, budget, repeat)

    enc_ours = timed(lambda: encode_frame(pdu, DST, SRC, APPID))
    dec_ours = timed(lambda: decode_frame(frame))
    try:
        encode_theirs, decode_theirs = _open61850()
    except ImportError as exc:
        why = f"open61850 not installed ({exc})"
        figures += [_skipped("GOOSE encode", "open61850", ">= 10x faster", why),
                    _skipped("GOOSE decode", "open61850", ">= 8x faster", why)]
    else:
        if encode_theirs() != frame:
            raise AssertionError("open61850 encodes the bench message to other bytes")
        figures.append(speedup("GOOSE encode, 121-byte frame", enc_ours,
                               "open61850 encode_goose_frame", timed(encode_theirs), 10))
        figures.append(speedup("GOOSE decode, 121-byte frame", dec_ours,
                               "open61850 decode_goose_frame (lenient default)",
                               timed(lambda: decode_theirs(frame)), 8))
    try:
        dissect = _scapy_dissect()
    except ImportError as exc:
        figures.append(_skipped("GOOSE decode vs scapy", "scapy Ether() dissection",
                                ">= 25x faster", f"scapy not installed ({exc})"))
    else:
        figures.append(speedup("GOOSE decode vs scapy, 121-byte frame", dec_ours,
                               "scapy Ether() dissection (ied.scapy_layers)",
                               timed(lambda: dissect(frame)), 25))
    figures.append(_libiec_floor(frame, dec_ours, timed))
    return figures


def _libiec_floor(frame: bytes, ours: Timing, timed: Callable[[Callable[[], object]], Timing]
                  ) -> Figure:
    """libiec61850's parse of the frame through ctypes, less the cost of a ctypes call that
    returns at once (a 0-byte frame): the C floor, for reference, no target. Minima, not
    medians: the difference of two sub-microsecond medians drowns in scheduling noise."""
    name = "libiec61850 C parse (floor)"
    try:
        parser = LibiecParser(bench_pdu().gocb_ref, APPID)
    except LibiecUnavailable as exc:
        return _skipped(name, "ours", "", str(exc))
    with parser:
        parser.parse(frame)
        if parser.view().st_num != 1:
            raise AssertionError("libiec61850 did not accept the bench frame")
        handle, receiver, size = parser.handle_message, parser.receiver, len(frame)
        full = timed(lambda: handle(receiver, frame, size))
        empty = timed(lambda: handle(receiver, frame, 0))
    floor = max(full.min_us - empty.min_us, 0.0)
    return Figure(
        name=name, value=floor, unit="us/frame", reference="our decode (min)",
        reference_value=ours.min_us, ratio=ours.min_us / floor if floor else None,
        detail=(f"GooseReceiver_handleMessage via ctypes {full.text()}; per-call overhead "
                f"(same call, 0-byte frame) {empty.text()}; floor = difference of minima"),
    )
