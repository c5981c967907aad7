"""The GOOSE publisher state machine with a fake clock: stNum/sqNum rules and wrap-around,
retransmission from MinTime doubling to the MaxTime heartbeat, TAL, `t` as the time of the
last change, simulation (S-bit and PDU field), ndsCom, confRev and VLAN from the config;
IEC 62351-6 signing with the current key, round-tripped to a secured subscriber."""

from __future__ import annotations

import itertools
from dataclasses import replace

import pytest

from ied.data import Data, UtcTime
from ied.goose.pdu import GooseFrame, decode_frame
from ied.goose.publisher import COUNTER_MAX, GoosePublisher, next_counter
from ied.goose.stream import GooseStreamConfig
from ied.goose.subscriber import GooseSubscriber
from ied.security.extension import verify
from ied.security.keys import Key, KeyRing, KeyStore
from ied.security.mac import HMAC_SHA256_128

SRC = bytes.fromhex("020000000001")
CONFIG = GooseStreamConfig(
    dst_mac=bytes.fromhex("010ccd010001"), appid=0x1001, gocb_ref="R12PROT/LLN0$GO$gcb",
    dat_set="R12PROT/LLN0$ds", conf_rev=3, go_id="R12", vlan_id=5, vlan_priority=6,
    min_time=0.002, max_time=0.032,
)
ON = (Data("boolean", True),)
OFF = (Data("boolean", False),)
UTC = 1_765_500_000.25


def decoded(frame: bytes) -> GooseFrame:
    return decode_frame(frame)


def run(pub: GoosePublisher, until: float) -> list[tuple[float, GooseFrame]]:
    """Poll exactly at each deadline, as the event loop does, collecting what is sent."""
    sent = []
    while pub.next_deadline() <= until:
        now = pub.next_deadline()
        sent += [(now, decoded(f)) for f in pub.poll(now)]
    return sent


def test_nothing_is_sent_before_the_first_change() -> None:
    pub = GoosePublisher(CONFIG, SRC)
    assert pub.pdu is None
    assert pub.next_deadline() == float("inf")
    assert pub.poll(100.0) == []


def test_first_change_goes_out_at_once_with_the_stream_identity() -> None:
    pub = GoosePublisher(CONFIG, SRC)
    frame = decoded(pub.change(ON, now=10.0, utc=UTC))
    h, pdu = frame.header, frame.pdu
    assert (h.dst, h.src, h.appid, h.vlan_id, h.vlan_priority) == (
        CONFIG.dst_mac, SRC, 0x1001, 5, 6)
    assert (pdu.gocb_ref, pdu.dat_set, pdu.go_id, pdu.conf_rev) == (
        CONFIG.gocb_ref, CONFIG.dat_set, "R12", 3)
    assert (pdu.st_num, pdu.sq_num, pdu.all_data) == (1, 0, ON)
    assert pdu.t == UtcTime.from_timestamp(UTC)
    assert not pdu.simulation and not h.simulation_bit and not pdu.nds_com
    assert pub.next_deadline() == pytest.approx(10.002)


def test_retransmissions_double_from_min_time_to_the_max_time_heartbeat() -> None:
    pub = GoosePublisher(CONFIG, SRC)
    first = decoded(pub.change(ON, now=0.0, utc=UTC))
    sent = run(pub, until=0.2)
    times = [now for now, _ in sent]
    gaps = [round(b - a, 6) for a, b in itertools.pairwise([0.0, *times])]
    assert gaps[:6] == [0.002, 0.004, 0.008, 0.016, 0.032, 0.032]
    assert all(g == 0.032 for g in gaps[4:])
    assert [f.pdu.sq_num for _, f in sent] == list(range(1, len(sent) + 1))
    assert {f.pdu.st_num for _, f in sent} == {1}
    # t stays the time of the change and the data does not move
    assert {f.pdu.t for _, f in sent} == {first.pdu.t}
    assert {f.pdu.all_data for _, f in sent} == {ON}


def test_tal_is_twice_the_interval_to_the_next_frame() -> None:
    pub = GoosePublisher(CONFIG, SRC)
    first = decoded(pub.change(ON, now=0.0, utc=UTC))
    assert first.pdu.time_allowed_to_live == 4          # next frame after 2 ms
    sent = run(pub, until=0.2)
    tal = [f.pdu.time_allowed_to_live for _, f in sent]
    assert tal[:5] == [8, 16, 32, 64, 64]
    for (now, frame), (later, _) in itertools.pairwise(sent):
        assert frame.pdu.time_allowed_to_live / 1000 == pytest.approx(2 * (later - now))


def test_tal_factor_is_configurable() -> None:
    pub = GoosePublisher(CONFIG, SRC, tal_factor=3.0)
    assert decoded(pub.change(ON, 0.0, UTC)).pdu.time_allowed_to_live == 6


def test_a_change_bumps_st_num_resets_sq_num_and_the_schedule() -> None:
    pub = GoosePublisher(CONFIG, SRC)
    pub.change(ON, 0.0, UTC)
    run(pub, until=0.1)
    frame = decoded(pub.change(OFF, now=0.1005, utc=UTC + 5))
    assert (frame.pdu.st_num, frame.pdu.sq_num, frame.pdu.all_data) == (2, 0, OFF)
    assert frame.pdu.t == UtcTime.from_timestamp(UTC + 5)
    assert frame.pdu.time_allowed_to_live == 4
    assert pub.next_deadline() == pytest.approx(0.1025)
    (now, retransmission), *_ = run(pub, until=0.11)
    assert now == pytest.approx(0.1025)
    assert (retransmission.pdu.st_num, retransmission.pdu.sq_num) == (2, 1)
    assert pub.pdu is not None and pub.pdu.st_num == 2


def test_late_poll_sends_one_frame_and_re_anchors() -> None:
    pub = GoosePublisher(CONFIG, SRC)
    pub.change(ON, 0.0, UTC)
    frames = pub.poll(1.0)  # many deadlines missed: one frame, not a burst
    assert len(frames) == 1
    assert decoded(frames[0]).pdu.sq_num == 1
    assert pub.next_deadline() == pytest.approx(1.004)
    assert pub.poll(1.0039) == []


def _force_counters(pub: GoosePublisher, st_num: int, sq_num: int) -> None:
    """White box: the publisher's state with these counters, as after 2^32 - 1 frames."""
    assert pub.pdu is not None
    pub._st_num, pub._sq_num, pub._pdu = st_num, sq_num, None


def test_counters_wrap_to_one_never_zero() -> None:
    assert next_counter(1) == 2
    assert next_counter(COUNTER_MAX - 1) == COUNTER_MAX
    assert next_counter(COUNTER_MAX) == 1
    pub = GoosePublisher(CONFIG, SRC)
    pub.change(ON, 0.0, UTC)
    # White box: put the counters at their maximum, as after 2^32 - 1 frames or changes.
    _force_counters(pub, 1, COUNTER_MAX)
    (retransmission,) = pub.poll(0.002)
    assert decoded(retransmission).pdu.sq_num == 1
    frame = decoded(pub.change(OFF, 0.003, UTC + 1))
    assert (frame.pdu.st_num, frame.pdu.sq_num) == (2, 0)
    _force_counters(pub, COUNTER_MAX, 5)
    frame = decoded(pub.change(ON, 0.004, UTC + 2))
    assert (frame.pdu.st_num, frame.pdu.sq_num) == (1, 0)


def test_simulation_sets_both_the_s_bit_and_the_pdu_field_and_nds_com() -> None:
    pub = GoosePublisher(CONFIG, SRC, simulation=True, nds_com=True)
    frames = [decoded(pub.change(ON, 0.0, UTC)), *(f for _, f in run(pub, until=0.01))]
    for frame in frames:
        assert frame.header.simulation_bit and frame.header.reserved1 == 0x8000
        assert frame.pdu.simulation and frame.pdu.nds_com


def test_untagged_stream() -> None:
    config = GooseStreamConfig(CONFIG.dst_mac, 1, "LD/LLN0$GO$g", "LD/LLN0$ds")
    frame = decoded(GoosePublisher(config, SRC).change(ON, 0.0, UTC))
    assert frame.header.vlan_id is None
    assert frame.pdu.go_id is None


@pytest.mark.parametrize(("min_time", "max_time"), [(0.0, 1.0), (0.5, 0.1), (-1.0, 1.0)])
def test_bad_timing_is_refused(min_time: float, max_time: float) -> None:
    config = GooseStreamConfig(CONFIG.dst_mac, 1, "g", "d", min_time=min_time,
                               max_time=max_time)
    with pytest.raises(ValueError):
        GoosePublisher(config, SRC)


def test_min_tal_is_a_floor_for_late_receivers() -> None:
    pub = GoosePublisher(CONFIG, SRC, min_tal=0.05)
    assert decoded(pub.change(ON, 0.0, UTC)).pdu.time_allowed_to_live == 50   # not 4
    tal = [f.pdu.time_allowed_to_live for _, f in run(pub, until=0.2)]
    assert tal[:5] == [50, 50, 50, 64, 64]  # 2 x 32 ms heartbeat is above the floor


OLD_KEY = Key(1, b"\x11" * 16, valid_until=UTC + 10)  # key times are UTC
NEW_KEY = Key(2, b"\x22" * 16, valid_from=UTC + 5)
RING = KeyRing(HMAC_SHA256_128, {k.key_id: k for k in (OLD_KEY, NEW_KEY)})


def test_signed_frames_round_trip_to_a_secured_subscriber_through_a_rotation() -> None:
    """Every frame, change or retransmission, is signed with the key current at `utc`: key 1
    until key 2 becomes valid at 5 s. The subscriber requiring a tag accepts them all."""
    secured = replace(CONFIG, security_required=True)
    sub = GooseSubscriber([secured], keys=KeyStore({CONFIG.gocb_ref: RING}))
    pub = GoosePublisher(CONFIG, SRC, keys=RING)
    plain = GoosePublisher(CONFIG, SRC)
    frames = [(0.0, pub.change(ON, 0.0, UTC))] + [
        (now, pub.poll(now, UTC + now)[0]) for now in (0.002, 0.006)]
    frames.append((6.0, pub.change(OFF, 6.0, UTC + 6)))
    only = {k.key_id: KeyRing(HMAC_SHA256_128, {k.key_id: k}) for k in (OLD_KEY, NEW_KEY)}
    for now, raw in frames:
        assert [e.kind for e in sub.receive(raw, now, UTC + now)] == ["accepted"]
        assert verify(raw, only[1 if now < 5 else 2], UTC + now) is None
    assert decoded(frames[0][1]).pdu == decoded(plain.change(ON, 0.0, UTC)).pdu
    assert decoded(frames[0][1]).header.reserved1 == 29  # the extension's length
    tampered = bytearray(pub.poll(6.002, UTC + 6.002)[0])
    tampered[-30] ^= 1  # the APDU's last octet: the boolean, OFF turned ON
    assert [e.reason for e in sub.receive(bytes(tampered), 6.002, UTC + 6.002)] == [
        "auth-bad-mac"]


def test_the_key_is_chosen_by_utc_not_by_the_schedule_clock() -> None:
    """`now` is the communication clock, near 0 in a fresh process: the key that signs is
    the one current at `utc`, whatever `now` reads."""
    pub = GoosePublisher(CONFIG, SRC, keys=RING)
    raw = pub.change(ON, 0.0, UTC + 6)
    assert verify(raw, KeyRing(HMAC_SHA256_128, {2: NEW_KEY}), UTC + 6) is None
    assert verify(raw, KeyRing(HMAC_SHA256_128, {1: OLD_KEY}), UTC + 6) == "auth-unknown-key"


def test_a_signed_publisher_polled_without_utc_fails_loudly() -> None:
    pub = GoosePublisher(CONFIG, SRC, keys=RING)
    pub.change(ON, 0.0, UTC)
    with pytest.raises(ValueError, match="utc"):
        pub.poll(1.0)
    plain = GoosePublisher(CONFIG, SRC)
    plain.change(ON, 0.0, UTC)
    assert plain.poll(1.0)  # a plain publisher needs no utc


def test_a_publisher_with_no_valid_key_refuses_to_send() -> None:
    pub = GoosePublisher(CONFIG, SRC, keys=KeyRing(HMAC_SHA256_128, {1: OLD_KEY}))
    with pytest.raises(ValueError, match="no key valid"):
        pub.change(ON, 0.0, UTC + 10)
