"""The SV publisher: smpCnt numbering and its wrap at smpRate, the nominal sample schedule,
noASDU batching, qualities and the simulation bit; IEC 62351-6 signing with the current key,
round-tripped to a secured subscriber."""

from __future__ import annotations

from dataclasses import replace

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ied.security.extension import sign, verify
from ied.security.keys import Key, KeyRing, KeyStore
from ied.security.mac import HMAC_SHA256
from ied.sv.pdu import SvAsdu, decode_frame, encode_frame
from ied.sv.publisher import SvPublisher
from ied.sv.stream import SvStreamConfig
from ied.sv.subscriber import SvSubscriber

SRC = bytes.fromhex("020000000004")
CONFIG = SvStreamConfig(dst_mac=bytes.fromhex("010ccd040001"), appid=0x4001, sv_id="MU01",
                        conf_rev=7, smp_rate=4000, vlan_id=1, vlan_priority=4)
VALUES = (1, -2, 3, -4, 5, -6, 7, -8)


def test_one_asdu_per_frame_with_the_stream_identity() -> None:
    pub = SvPublisher(CONFIG, SRC, smp_synch=2)
    raw = pub.sample(VALUES)
    assert raw is not None
    frame = decode_frame(raw)
    h = frame.header
    assert (h.dst, h.src, h.appid, h.vlan_id, h.vlan_priority, h.simulation_bit) == (
        CONFIG.dst_mac, SRC, 0x4001, 1, 4, False)
    (asdu,) = frame.asdus
    assert (asdu.sv_id, asdu.smp_cnt, asdu.conf_rev, asdu.smp_synch, asdu.dat_set) == (
        "MU01", 0, 7, 2, None)
    assert asdu.samples == tuple((v, 0) for v in VALUES)


def test_smp_cnt_counts_and_wraps_each_second() -> None:
    pub = SvPublisher(CONFIG, SRC)
    counts = []
    for _ in range(CONFIG.smp_rate + 3):
        raw = pub.sample(VALUES)
        assert raw is not None
        counts.append(decode_frame(raw).asdus[0].smp_cnt)
    assert counts == [*range(CONFIG.smp_rate), 0, 1, 2]
    assert pub.smp_cnt == 3


def test_next_deadline_follows_the_nominal_rate_from_start() -> None:
    pub = SvPublisher(CONFIG, SRC, start=100.0)
    assert pub.next_deadline() == 100.0
    for _ in range(10):
        pub.sample(VALUES)
    assert pub.next_deadline() == pytest.approx(100.0 + 10 / 4000)


def test_no_asdu_batches_samples_into_one_frame() -> None:
    config = SvStreamConfig(CONFIG.dst_mac, 0x4001, "MU01", dat_set="MU/LLN0$ds",
                            smp_rate=4800, no_asdu=3)
    pub = SvPublisher(config, SRC)
    assert pub.sample(VALUES) is None
    assert pub.sample(VALUES) is None
    raw = pub.sample(VALUES)
    assert raw is not None
    frame = decode_frame(raw)
    assert [a.smp_cnt for a in frame.asdus] == [0, 1, 2]
    assert {a.dat_set for a in frame.asdus} == {"MU/LLN0$ds"}
    assert frame.header.vlan_id is None


def test_qualities_and_simulation() -> None:
    pub = SvPublisher(CONFIG, SRC, simulation=True)
    qualities = (0, 1, 2, 0x2000, 0, 0, 0, 0x800)
    raw = pub.sample(VALUES, qualities)
    assert raw is not None
    frame = decode_frame(raw)
    assert frame.header.simulation_bit
    assert frame.asdus[0].samples == tuple(zip(VALUES, qualities, strict=True))


def test_quality_count_must_match() -> None:
    with pytest.raises(ValueError):
        SvPublisher(CONFIG, SRC).sample(VALUES, (0,))


@settings(max_examples=50, deadline=None)
@given(st.integers(1, 8), st.none() | st.just("MU1MU/LLN0$dsMeas"),
       st.lists(st.integers(-(2**31), 2**31 - 1), min_size=8, max_size=8))
def test_frames_after_the_first_equal_a_full_encode(channels: int, dat_set: str | None,
                                                    seed_values: list[int]) -> None:
    """The patched template (smpCnt and sample only) must be byte for byte the encoder's."""
    config = SvStreamConfig(dst_mac=bytes.fromhex("010ccd040001"), appid=0x4001,
                            sv_id="MU1MU/smvMeas", dat_set=dat_set, vlan_id=20, smp_rate=50,
                            num_channels=channels)
    publisher = SvPublisher(config, bytes(6))
    for k in range(120):  # wraps smpCnt at 50 twice
        values = tuple(seed_values[(i + k) % 8] for i in range(channels))
        # every third sample without qualities (all good), the patch's values-only path
        qualities = None if k % 3 == 1 else tuple((k * 7 + i) % 4 for i in range(channels))
        count = publisher.smp_cnt
        frame = publisher.sample(values, qualities)
        expected = encode_frame(
            (SvAsdu(sv_id=config.sv_id, smp_cnt=count, conf_rev=1, smp_synch=1,
                    samples=tuple(zip(values, qualities or (0,) * channels, strict=True)),
                    dat_set=dat_set),),
            config.dst_mac, bytes(6), config.appid, 20, 4, False)
        assert frame == expected, k


def test_first_sample_and_skip_number_samples_by_their_instant() -> None:
    pub = SvPublisher(CONFIG, SRC, start=100.0, first_sample=1)
    assert pub.smp_cnt == 1 and pub.next_deadline() == pytest.approx(100.0)
    first = pub.sample(VALUES)
    assert first is not None and decode_frame(first).asdus[0].smp_cnt == 1
    pub.skip(3)
    later = pub.sample(VALUES)
    assert later is not None and decode_frame(later).asdus[0].smp_cnt == 5


def test_signed_samples_round_trip_to_a_secured_subscriber_through_a_rotation() -> None:
    """Template-patched frames are signed too, each with the key current at its sample's
    `utc`: key 1, then key 2 from 0.5 s on (2000 samples at 4000/s)."""
    utc0 = 1_765_500_000.0  # key times are UTC; the schedule starts at 0
    old = Key(1, b"\x11" * 16, valid_until=utc0 + 1.0)
    new = Key(2, b"\x22" * 16, valid_from=utc0 + 0.5)
    ring = KeyRing(HMAC_SHA256, {k.key_id: k for k in (old, new)})
    sub = SvSubscriber([replace(CONFIG, security_required=True)],
                       keys=KeyStore({CONFIG.sv_id: ring}))
    pub, plain = SvPublisher(CONFIG, SRC, keys=ring), SvPublisher(CONFIG, SRC)
    for n in range(2003):
        now = pub.next_deadline()
        raw, unsigned = pub.sample(VALUES, utc=utc0 + now), plain.sample(VALUES)
        assert raw is not None and unsigned is not None
        assert decode_frame(raw).asdus == decode_frame(unsigned).asdus
        assert [e.kind for e in sub.receive(raw, now, utc0 + now)] == ["accepted"]
        if n in (0, 1, 1999, 2000, 2002):
            key = old if now < 0.5 else new
            assert verify(raw, KeyRing(HMAC_SHA256, {key.key_id: key}), utc0 + now) is None
    unsigned = plain.sample(VALUES)
    assert unsigned is not None
    forged = sign(unsigned, Key(2, b"\x33" * 16), HMAC_SHA256)
    now = pub.next_deadline()
    assert [e.reason for e in sub.receive(forged, now, utc0 + now)] == ["auth-bad-mac"]
    with pytest.raises(ValueError, match="utc"):
        pub.sample(VALUES)  # a signed sample needs the time its key is chosen by
