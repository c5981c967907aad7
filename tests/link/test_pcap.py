from __future__ import annotations

import contextlib
import io
import math
import shutil
import struct
import subprocess
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ied.link.pcap import (
    LINKTYPE_ETHERNET,
    LINKTYPE_LINUX_SLL,
    LINKTYPE_LINUX_SLL2,
    CapturedPacket,
    PcapError,
    PcapReader,
    PcapWriter,
    read_pcap,
)

INTEROP_DATA = Path(__file__).resolve().parents[2] / ".." / "shared" / "interop-data"
CAPTURES = sorted((INTEROP_DATA / "pcap").glob("*.pcap*")) if INTEROP_DATA.is_dir() else []

DST = bytes.fromhex("010ccd010001")
SRC = bytes.fromhex("000023063235")
TAGGED = DST + SRC + bytes.fromhex("8100800a88b8") + b"goose" * 10
PLAIN = DST + SRC + b"\x88\xba" + b"sv" * 30


def tshark_fields(path: Path, *fields: str) -> list[list[str]]:
    if shutil.which("tshark") is None:
        pytest.skip("tshark is not installed")
    argv = ["tshark", "-r", str(path), "-T", "fields", "-E", "separator=/t"]
    for field in fields:
        argv += ["-e", field]
    out = subprocess.run(argv, capture_output=True, text=True, check=True).stdout
    return [line.split("\t") for line in out.splitlines()]


def vlan_ids(rest: bytes) -> str:
    """VLAN ids the way tshark's vlan.id field lists them."""
    ids = []
    while rest[:2] in (b"\x81\x00", b"\x88\xa8"):
        ids.append(str(int.from_bytes(rest[2:4], "big") & 0x0FFF))
        rest = rest[4:]
    return ",".join(ids)


# --- the third-party captures, checked against Wireshark ---------------------------------


@pytest.mark.parametrize("path", CAPTURES, ids=[p.name for p in CAPTURES])
def test_interop_capture_matches_tshark(path: Path) -> None:
    fields = ("frame.number", "eth.dst", "eth.src", "sll.src.eth", "vlan.id", "frame.time_epoch")
    expected = tshark_fields(path, *fields)
    packets = read_pcap(path)
    assert len(packets) == len(expected)
    for packet, (number, eth_dst, eth_src, sll_src, vlan_id, epoch) in zip(
        packets, expected, strict=True
    ):
        dst, src, rest = packet.l2()
        assert packet.index == int(number)
        assert (dst.hex(":") if dst else "") == eth_dst
        assert (src.hex(":") if src else "") == (eth_src or sll_src)
        assert vlan_ids(rest) == vlan_id
        assert packet.timestamp == pytest.approx(float(epoch), abs=1e-6)


def test_interop_data_is_there() -> None:
    if not CAPTURES:
        pytest.skip(f"interop captures not found under {INTEROP_DATA.resolve()}")
    assert any(p.suffix == ".pcapng" for p in CAPTURES)


def test_cooked_capture_shows_the_vlan0_tag_where_the_protocol_field_is() -> None:
    path = INTEROP_DATA / "pcap" / "libiec61850_sll_vlan0_goose.pcapng"
    if not path.is_file():
        pytest.skip(f"interop capture not found: {path.resolve()}")
    first = read_pcap(path)[0]
    assert first.link_type == LINKTYPE_LINUX_SLL
    dst, src, rest = first.l2()
    assert dst is None
    assert src is not None and len(src) == 6
    assert rest[:2] == b"\x81\x00" and int.from_bytes(rest[2:4], "big") & 0x0FFF == 0
    assert rest[4:6] == b"\x88\xb8"


# --- synthetic files in every supported layout -------------------------------------------


def classic(bo: str, nanosecond: bool, records: list[tuple[int, int, bytes]]) -> bytes:
    magic = 0xA1B23C4D if nanosecond else 0xA1B2C3D4
    out = struct.pack(f"{bo}IHHiIII", magic, 2, 4, 0, 0, 65535, LINKTYPE_ETHERNET)
    for seconds, fraction, data in records:
        out += struct.pack(f"{bo}IIII", seconds, fraction, len(data), len(data)) + data
    return out


def modified(bo: str, records: list[tuple[int, int, bytes]]) -> bytes:
    """Kuznetzov's modified pcap: magic a1b2cd34, microseconds, and after each standard
    record header the interface index, protocol (EtherType) and packet type."""
    out = struct.pack(f"{bo}IHHiIII", 0xA1B2CD34, 2, 4, 0, 0, 65535, LINKTYPE_ETHERNET)
    for seconds, fraction, data in records:
        out += struct.pack(f"{bo}IIIIIHBx", seconds, fraction, len(data), len(data), 3,
                           0x88B8, 0) + data
    return out


def block(bo: str, block_type: int, body: bytes) -> bytes:
    body += b"\x00" * (-len(body) % 4)
    total = len(body) + 12
    return struct.pack(f"{bo}II", block_type, total) + body + struct.pack(f"{bo}I", total)


def option(bo: str, code: int, value: bytes) -> bytes:
    return struct.pack(f"{bo}HH", code, len(value)) + value + b"\x00" * (-len(value) % 4)


def shb(bo: str) -> bytes:
    body = struct.pack(f"{bo}IHHq", 0x1A2B3C4D, 1, 0, -1) + option(bo, 4, b"ied-test")
    return block(bo, 0x0A0D0D0A, body + option(bo, 0, b""))


def idb(bo: str, link_type: int, tsresol: int | None = None, tsoffset: int = 0) -> bytes:
    body = struct.pack(f"{bo}HHI", link_type, 0, 0) + option(bo, 2, b"eth0")
    if tsresol is not None:
        body += option(bo, 9, bytes([tsresol]))
    if tsoffset:
        body += option(bo, 14, struct.pack(f"{bo}q", tsoffset))
    return block(bo, 1, body + option(bo, 0, b""))


def epb(bo: str, iface: int, ticks: int, data: bytes) -> bytes:
    head = struct.pack(f"{bo}IIIII", iface, ticks >> 32, ticks & 0xFFFFFFFF, len(data), len(data))
    return block(bo, 6, head + data + b"\x00" * (-len(data) % 4) + option(bo, 1, b"comment"))


def spb(bo: str, data: bytes) -> bytes:
    return block(bo, 3, struct.pack(f"{bo}I", len(data)) + data)


def pb(bo: str, iface: int, ticks: int, data: bytes) -> bytes:
    head = struct.pack(
        f"{bo}HHIIII", iface, 0, ticks >> 32, ticks & 0xFFFFFFFF, len(data), len(data)
    )
    return block(bo, 2, head + data)


def sll(data: bytes) -> bytes:
    """Linux cooked v1 header (packet type 3, ARPHRD_ETHER) in front of frame[12:]."""
    return struct.pack("!HHH8s", 3, 1, 6, data[6:12]) + data[12:]


def sll2(data: bytes) -> bytes:
    return data[12:14] + struct.pack("!HIHBB8s", 0, 2, 1, 3, 6, data[6:12]) + data[14:]


def read(raw: bytes) -> list[CapturedPacket]:
    return read_pcap(io.BytesIO(raw))


@pytest.mark.parametrize("bo", ["<", ">"])
@pytest.mark.parametrize("nanosecond", [False, True])
def test_classic_pcap_in_both_byte_orders_and_resolutions(bo: str, nanosecond: bool) -> None:
    units = 10**9 if nanosecond else 10**6
    raw = classic(bo, nanosecond, [(1700000000, units // 4, TAGGED), (1700000001, 7, PLAIN)])
    with PcapReader(io.BytesIO(raw)) as reader:
        assert reader.format == "pcap"
        packets = list(reader)
    assert [p.data for p in packets] == [TAGGED, PLAIN]
    assert [p.index for p in packets] == [1, 2]
    assert {p.link_type for p in packets} == {LINKTYPE_ETHERNET}
    assert packets[0].timestamp == 1700000000.25
    assert packets[1].timestamp == pytest.approx(1700000001 + 7 / units, abs=1e-9)


@pytest.mark.parametrize("bo", ["<", ">"])
def test_modified_pcap_records_carry_eight_more_bytes(bo: str) -> None:
    raw = modified(bo, [(1700000000, 250000, TAGGED), (1700000001, 7, PLAIN)])
    with PcapReader(io.BytesIO(raw)) as reader:
        assert reader.format == "pcap"
        packets = list(reader)
    assert [p.data for p in packets] == [TAGGED, PLAIN]
    assert packets[0].timestamp == 1700000000.25
    assert packets[1].timestamp == pytest.approx(1700000001.000007, abs=1e-9)


@pytest.mark.parametrize("kind", ["modified", "nanosecond"])
def test_pcap_variants_read_the_same_in_tshark(kind: str, tmp_path: Path) -> None:
    records = [(1700000000, 250000, TAGGED), (1700000001, 7, PLAIN), (1700000002, 0, TAGGED)]
    path = tmp_path / f"{kind}.pcap"
    path.write_bytes(modified("<", records) if kind == "modified"
                     else classic(">", True, records))
    expected = tshark_fields(path, "frame.number", "frame.cap_len", "frame.time_epoch")
    packets = read_pcap(path)
    assert [(p.index, len(p.data)) for p in packets] == [
        (int(number), int(length)) for number, length, _ in expected]
    for packet, (_, _, epoch) in zip(packets, expected, strict=True):
        assert packet.timestamp == pytest.approx(float(epoch), abs=1e-6)


def pcapng_section(bo: str) -> bytes:
    """Two interfaces with different resolutions, every packet block kind, and blocks the
    reader must skip (name resolution, interface statistics, a custom block)."""
    return (
        shb(bo)
        + idb(bo, LINKTYPE_ETHERNET)  # default resolution: microseconds
        + idb(bo, LINKTYPE_LINUX_SLL2, tsresol=9, tsoffset=1000)  # ns, offset 1000 s
        + block(bo, 4, option(bo, 0, b""))
        + epb(bo, 0, 1_700_000_000_500_000, TAGGED)
        + block(bo, 5, struct.pack(f"{bo}III", 0, 0, 0))
        + epb(bo, 1, 1_700_000_000_000_000_123, sll2(PLAIN))
        + block(bo, 0x00000BAD, b"custom")
        + spb(bo, PLAIN)
        + pb(bo, 0, 1_700_000_002_000_000, TAGGED)
    )


@pytest.mark.parametrize("bo", ["<", ">"])
def test_pcapng_blocks_interfaces_and_resolutions(bo: str) -> None:
    with PcapReader(io.BytesIO(pcapng_section(bo))) as reader:
        assert reader.format == "pcapng"
        packets = list(reader)
    assert [p.index for p in packets] == [1, 2, 4, 5]  # the custom block is frame 3
    assert [p.link_type for p in packets] == [1, LINKTYPE_LINUX_SLL2, 1, 1]
    assert [p.data for p in packets] == [TAGGED, sll2(PLAIN), PLAIN, TAGGED]
    assert packets[0].timestamp == 1_700_000_000.5
    assert packets[1].timestamp == pytest.approx(1_700_001_000.000000123, abs=1e-6)
    assert packets[2].timestamp == 0.0  # a simple packet block has no time
    assert packets[3].timestamp == 1_700_000_002.0


def test_pcapng_sections_reset_byte_order_and_interfaces() -> None:
    two = pcapng_section("<") + pcapng_section(">")
    packets = read(two)
    assert [p.index for p in packets] == [1, 2, 4, 5, 6, 7, 9, 10]
    assert [p.data for p in packets[4:]] == [TAGGED, sll2(PLAIN), PLAIN, TAGGED]
    stale = pcapng_section("<") + shb(">") + epb(">", 0, 0, TAGGED)
    with pytest.raises(PcapError, match="undescribed interface 0"):
        read(stale)


def test_pcapng_binary_timestamp_resolution() -> None:
    raw = shb("<") + idb("<", 1, tsresol=0x80 | 10) + epb("<", 0, 3 * 1024 + 512, PLAIN)
    assert read(raw)[0].timestamp == 3.5


def test_synthetic_pcapng_reads_the_same_in_tshark(tmp_path: Path) -> None:
    path = tmp_path / "both.pcapng"
    path.write_bytes(pcapng_section(">") + pcapng_section("<"))
    expected = {
        int(number): (int(length), epoch)
        for number, length, epoch in tshark_fields(
            path, "frame.number", "frame.cap_len", "frame.time_epoch"
        )
    }
    packets = read_pcap(path)
    assert max(p.index for p in packets) == max(expected)  # same numbering at the end
    for packet in packets:
        length, epoch = expected[packet.index]
        assert len(packet.data) == length
        if packet.timestamp:
            assert packet.timestamp == pytest.approx(float(epoch), abs=1e-6)
        else:
            assert epoch == ""  # tshark has no time for a simple packet block either


# --- the Ethernet view of each link type -------------------------------------------------


def test_l2_for_each_link_type() -> None:
    assert CapturedPacket(1, 0.0, LINKTYPE_ETHERNET, TAGGED).l2() == (DST, SRC, TAGGED[12:])
    assert CapturedPacket(1, 0.0, LINKTYPE_LINUX_SLL, sll(TAGGED)).l2() == (
        None,
        SRC,
        TAGGED[12:],
    )
    assert CapturedPacket(1, 0.0, LINKTYPE_LINUX_SLL2, sll2(PLAIN)).l2() == (
        None,
        SRC,
        PLAIN[12:],
    )
    no_address = struct.pack("!HHH8s", 0, 772, 0, b"") + b"\x88\xb8payload"
    assert CapturedPacket(1, 0.0, LINKTYPE_LINUX_SLL, no_address).l2() == (
        None,
        None,
        b"\x88\xb8payload",
    )


@pytest.mark.parametrize(
    ("link_type", "size"), [(LINKTYPE_ETHERNET, 13), (LINKTYPE_LINUX_SLL, 15), (276, 19)]
)
def test_l2_of_a_short_frame_is_a_pcap_error(link_type: int, size: int) -> None:
    with pytest.raises(PcapError, match=r"frame 3: .* too short"):
        CapturedPacket(3, 0.0, link_type, bytes(size)).l2()


def test_l2_of_a_non_ethernet_link_type_is_a_pcap_error() -> None:
    with pytest.raises(PcapError, match="link type 101"):
        CapturedPacket(1, 0.0, 101, bytes(40)).l2()


# --- broken input ------------------------------------------------------------------------


def test_missing_file_and_foreign_file(tmp_path: Path) -> None:
    with pytest.raises(PcapError, match="No such file"):
        read_pcap(tmp_path / "absent.pcap")
    text = tmp_path / "notes.txt"
    text.write_text("hello, not a capture")
    with pytest.raises(PcapError, match="not a pcap or pcapng file"):
        read_pcap(text)


NO_PACKETS = classic("<", False, [])
ONE_PACKET = classic("<", False, [(0, 0, PLAIN)])
HUGE_RECORD = NO_PACKETS + struct.pack("<IIII", 0, 0, 1 << 30, 0)
SHB_ONLY = shb("<")
WITH_IDB = SHB_ONLY + idb("<", 1)
OVERLONG_EPB = WITH_IDB + block("<", 6, struct.pack("<IIIII", 0, 0, 0, 99, 99))


@pytest.mark.parametrize(
    ("raw", "reason"),
    [
        (b"", "truncated file header"),
        (NO_PACKETS[:20], "truncated file header"),
        (ONE_PACKET[:-1], "truncated data of frame 1"),
        (ONE_PACKET[:30], "truncated record header of frame 1"),
        (struct.pack("<IHHiIII", 0xA1B2C3D4, 3, 0, 0, 0, 0, 1), "unsupported pcap version"),
        (HUGE_RECORD, "not plausible"),
        (SHB_ONLY[:-4] + b"\x00\x00\x00\x00", "lengths disagree"),
        (SHB_ONLY[:8] + b"\x01\x02\x03\x04", "byte-order magic"),
        (SHB_ONLY + idb("<", 1)[:-1], "truncated block"),
        (SHB_ONLY + struct.pack("<II", 6, 13), "length 13 is not valid"),
        (SHB_ONLY + epb("<", 0, 0, PLAIN), "undescribed interface"),
        (WITH_IDB + block("<", 6, b"\x00" * 8), "packet block too short"),
        (OVERLONG_EPB, "runs past"),
    ],
)
def test_broken_files_raise_pcap_error_with_a_reason(raw: bytes, reason: str) -> None:
    with pytest.raises(PcapError, match=reason):
        read(raw)


VALID_FILES = [
    classic("<", False, [(1, 2, TAGGED), (3, 4, PLAIN)]),
    classic(">", True, [(1, 2, TAGGED), (3, 4, PLAIN)]),
    pcapng_section("<"),
    pcapng_section(">"),
]


@given(st.sampled_from(VALID_FILES), st.data())
def test_any_truncation_gives_a_prefix_then_pcap_error(raw: bytes, data: st.DataObject) -> None:
    whole = read(raw)
    cut = data.draw(st.integers(0, len(raw) - 1))
    got: list[CapturedPacket] = []
    try:
        with PcapReader(io.BytesIO(raw[:cut])) as reader:
            got.extend(reader)
    except PcapError:
        pass
    assert got == whole[: len(got)]
    assert len(got) < len(whole) or cut == len(raw)


@settings(max_examples=300)
@given(st.sampled_from(VALID_FILES), st.data())
def test_garbled_files_raise_only_pcap_error(raw: bytes, data: st.DataObject) -> None:
    garbled = bytearray(raw)
    for _ in range(data.draw(st.integers(1, 8))):
        garbled[data.draw(st.integers(0, len(raw) - 1))] = data.draw(st.integers(0, 255))
    try:
        for packet in read(bytes(garbled)):
            with contextlib.suppress(PcapError):
                packet.l2()
    except PcapError as exc:
        assert str(exc) and "\n" not in str(exc)


@given(st.binary(max_size=200))
def test_arbitrary_bytes_raise_only_pcap_error(raw: bytes) -> None:
    with contextlib.suppress(PcapError):
        read(raw)


# --- the writer --------------------------------------------------------------------------

frames = st.binary(min_size=14, max_size=1600)
times = st.floats(0, 2**32 - 1, allow_nan=False, allow_infinity=False)


@given(st.lists(st.tuples(frames, times), max_size=20), st.booleans())
def test_writer_reader_round_trip(records: list[tuple[bytes, float]], nanosecond: bool) -> None:
    out = io.BytesIO()
    with PcapWriter(out, nanosecond=nanosecond) as writer:
        for frame, timestamp in records:
            writer.write(frame, timestamp)
    packets = read(out.getvalue())
    assert [(p.index, p.link_type, p.data) for p in packets] == [
        (n, LINKTYPE_ETHERNET, frame) for n, (frame, _) in enumerate(records, 1)
    ]
    resolution = 1e-9 if nanosecond else 1e-6
    for packet, (_, timestamp) in zip(packets, records, strict=True):
        assert abs(packet.timestamp - timestamp) <= resolution / 2 + 4 * math.ulp(timestamp)


def test_writer_output_reads_the_same_in_tshark(tmp_path: Path) -> None:
    path = tmp_path / "ours.pcap"
    stamps = (1_700_000_000.125, 1_700_000_001.5)  # exact in binary floating point
    with PcapWriter(path) as writer:
        writer.write(TAGGED, stamps[0])
        writer.write(PLAIN, stamps[1])
    expected = tshark_fields(path, "eth.src", "vlan.id", "frame.time_epoch")
    assert expected == [
        [SRC.hex(":"), "10", f"{stamps[0]:.9f}"],
        [SRC.hex(":"), "", f"{stamps[1]:.9f}"],
    ]


def test_writer_flushes_each_packet_when_asked(tmp_path: Path) -> None:
    path = tmp_path / "live.pcap"
    with PcapWriter(path, flush=True, nanosecond=False) as writer:
        writer.write(PLAIN)
        assert [p.data for p in read_pcap(path)] == [PLAIN]
        writer.write(TAGGED)
        assert len(read_pcap(path)) == 2


def test_writer_truncates_to_snaplen_and_stamps_now_by_default() -> None:
    out = io.BytesIO()
    with PcapWriter(out, snaplen=20) as writer:
        writer.write(PLAIN)
    (packet,) = read(out.getvalue())
    assert packet.data == PLAIN[:20]
    assert packet.timestamp > 1.6e9


@pytest.mark.parametrize("timestamp", [-1.0, 2.0**32, math.nan, math.inf])
def test_writer_rejects_timestamps_pcap_cannot_hold(timestamp: float) -> None:
    with PcapWriter(io.BytesIO()) as writer, pytest.raises(ValueError):
        writer.write(PLAIN, timestamp)
