"""Codec speed on one 121-byte GOOSE frame (Ethernet header included, untagged): our encoder
and decoder against open61850's (which must produce and read the very same bytes), scapy's
dissection, and libiec61850's C parse as the floor. The bench's SV frame is made here too,
for the parts that need one."""

from __future__ import annotations

from collections.abc import Callable
from datetime import UTC, datetime
from typing import Any

from ied.bench.figures import Figure, Timing, speedup, time_call, time_pair
from ied.bench.libiec import LibiecParser, LibiecUnavailable
from ied.data import BitString, Data, UtcTime
from ied.goose.pdu import GoosePdu, decode_frame, encode_frame
from ied.sv.pdu import SvAsdu
from ied.sv.pdu import encode_frame as encode_sv_frame

FRAME_LEN = 121
DST = bytes.fromhex("010ccd010001")
SRC = bytes.fromhex("020000000012")
APPID = 0x0012
SV_DST = bytes.fromhex("010ccd040001")
SV_APPID = 0x4000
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


def bench_sv_frame(appid: int = SV_APPID) -> bytes:
    """One 9-2LE ASDU of merging unit MU01: eight channels, as the relays subscribe to."""
    asdu = SvAsdu("MU01", smp_cnt=7, conf_rev=1, smp_synch=1,
                  samples=tuple((1000 * i, 0) for i in range(8)), dat_set="MU01LD/LLN0$PhsMeas1")
    return encode_sv_frame((asdu,), SV_DST, SRC, appid)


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


ENCODE = "GOOSE encode, 121-byte frame"
DECODE = "GOOSE decode, 121-byte frame"
DECODE_SCAPY = "GOOSE decode vs scapy, 121-byte frame"
C_FLOOR = "libiec61850 C parse (floor)"


def _skipped(name: str, reference: str, target: str, why: str) -> Figure:
    return Figure(name=name, value=None, unit="us/frame", reference=reference, target=target,
                  detail=f"not measured: {why}")


def run(quick: bool) -> list[Figure]:
    """The codec figures; ours and each reference are timed in alternating repeats."""
    budget, repeat = (0.01, 3) if quick else (0.2, 7)
    frame = bench_frame()
    pdu = bench_pdu()

    def encode_ours() -> bytes:
        return encode_frame(pdu, DST, SRC, APPID)

    def decode_ours() -> object:
        return decode_frame(frame)

    def versus(name: str, ours: Callable[[], object], reference: str,
               theirs: Callable[[], object], target: float) -> Figure:
        mine, other = time_pair(ours, theirs, budget, repeat)
        return speedup(name, mine, reference, other, target)

    figures: list[Figure] = []
    try:
        encode_theirs, decode_theirs = _open61850()
    except ImportError as exc:
        why = f"open61850 not installed ({exc})"
        figures += [_skipped(ENCODE, "open61850", ">= 10x faster", why),
                    _skipped(DECODE, "open61850", ">= 8x faster", why)]
    else:
        if encode_theirs() != frame:
            raise AssertionError("open61850 encodes the bench message to other bytes")
        figures.append(versus(ENCODE, encode_ours, "open61850 encode_goose_frame",
                              encode_theirs, 10))
        figures.append(versus(DECODE, decode_ours,
                              "open61850 decode_goose_frame (lenient default)",
                              lambda: decode_theirs(frame), 8))
    try:
        dissect = _scapy_dissect()
    except ImportError as exc:
        figures.append(_skipped(DECODE_SCAPY, "scapy Ether() dissection", ">= 25x faster",
                                f"scapy not installed ({exc})"))
    else:
        figures.append(versus(DECODE_SCAPY, decode_ours,
                              "scapy Ether() dissection (ied.scapy_layers)",
                              lambda: dissect(frame), 25))
    figures.append(_libiec_floor(frame, time_call(decode_ours, budget, repeat), budget, repeat))
    return figures


def _libiec_floor(frame: bytes, ours: Timing, budget: float, repeat: int) -> Figure:
    """libiec61850's parse of the frame through ctypes, less the cost of a ctypes call that
    returns at once (a 0-byte frame): the C floor, for reference, no target. Minima, not
    medians: the difference of two sub-microsecond medians drowns in scheduling noise."""
    name = C_FLOOR
    try:
        parser = LibiecParser(bench_pdu().gocb_ref, APPID)
    except LibiecUnavailable as exc:
        return _skipped(name, "ours", "", str(exc))
    with parser:
        parser.parse(frame)
        if parser.view().st_num != 1:
            raise AssertionError("libiec61850 did not accept the bench frame")
        handle, receiver, size = parser.handle_message, parser.receiver, len(frame)
        full, empty = time_pair(lambda: handle(receiver, frame, size),
                                lambda: handle(receiver, frame, 0), budget, repeat)
    floor = max(full.min_us - empty.min_us, 0.0)
    return Figure(
        name=name, value=floor, unit="us/frame", reference="our decode (min)",
        reference_value=ours.min_us, ratio=ours.min_us / floor if floor else None,
        detail=(f"GooseReceiver_handleMessage via ctypes {full.text()}; per-call overhead "
                f"(same call, 0-byte frame) {empty.text()}; floor = difference of minima"),
    )
