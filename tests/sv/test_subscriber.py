"""The SV subscriber: demux on dst MAC + APPID + svID, smpCnt gaps and duplicates across the
wrap, stream loss from a timer and recovery, confRev and simulation checks."""

from __future__ import annotations

from dataclasses import replace

import pytest

from ied.security.extension import sign
from ied.security.keys import Key, KeyRing, KeyStore
from ied.security.mac import HMAC_SHA256_128
from ied.supervision import WireEvent
from ied.sv.pdu import SvAsdu, encode_frame
from ied.sv.stream import SvStreamConfig
from ied.sv.subscriber import SvSubscriber

SRC = bytes.fromhex("020000000004")
CONFIG = SvStreamConfig(dst_mac=bytes.fromhex("010ccd040001"), appid=0x4001, sv_id="MU01",
                        conf_rev=1, smp_rate=4000)
ASDU = SvAsdu(sv_id="MU01", smp_cnt=0, conf_rev=1, smp_synch=2, samples=((5, 0),) * 8)
PERIOD = 1 / 4000


def frame(*counts: int, dst: bytes = CONFIG.dst_mac, appid: int = 0x4001, sbit: bool = False,
          **changes: object) -> bytes:
    asdus = tuple(replace(ASDU, smp_cnt=c, **changes) for c in counts)  # type: ignore[arg-type]
    return encode_frame(asdus, dst, SRC, appid, simulation_bit=sbit)


def kinds(events: list[WireEvent]) -> list[tuple[str, str]]:
    return [(e.kind, e.reason) for e in events]


@pytest.fixture
def sub() -> SvSubscriber:
    return SvSubscriber([CONFIG])


def test_consecutive_samples_are_accepted_across_the_wrap(sub: SvSubscriber) -> None:
    events = []
    for i, count in enumerate((3998, 3999, 0, 1)):
        events += sub.receive(frame(count), i * PERIOD)
    assert kinds(events) == [("accepted", "sample")] * 4
    (asdu,) = events[-1].message.asdus  # type: ignore[attr-defined]
    assert asdu.smp_cnt == 1 and asdu.samples == ASDU.samples


@pytest.mark.parametrize(("second", "missing"), [(2, 1), (5, 4), (3999, 3998)])
def test_gap_reports_how_many_samples_are_missing(sub: SvSubscriber, second: int,
                                                  missing: int) -> None:
    sub.receive(frame(0), 0.0)
    events = sub.receive(frame(second), PERIOD)
    assert kinds(events) == [("gap", "smpcnt-gap"), ("accepted", "sample")]
    assert events[0].detail == f"{missing} samples missing before {second}"


def test_repeated_sample_is_a_duplicate(sub: SvSubscriber) -> None:
    sub.receive(frame(7), 0.0)
    assert kinds(sub.receive(frame(7), PERIOD)) == [("rejected", "duplicate")]
    assert kinds(sub.receive(frame(8), 2 * PERIOD)) == [("accepted", "sample")]


def test_gap_across_the_wrap(sub: SvSubscriber) -> None:
    sub.receive(frame(3998), 0.0)
    events = sub.receive(frame(2), PERIOD)
    assert events[0].detail == "3 samples missing before 2"


def test_every_asdu_of_a_frame_is_supervised(sub: SvSubscriber) -> None:
    assert kinds(sub.receive(frame(0, 1, 1, 3), 0.0)) == [
        ("accepted", "sample"), ("accepted", "sample"), ("rejected", "duplicate"),
        ("gap", "smpcnt-gap"), ("accepted", "sample")]


def test_stream_loss_from_the_timer_and_recovery(sub: SvSubscriber) -> None:
    assert sub.next_deadline() == float("inf")
    sub.receive(frame(10), 1.0)
    timeout = 20 * PERIOD                       # loss_periods frame periods
    assert sub.next_deadline() == pytest.approx(1.0 + timeout)
    assert sub.poll(1.0 + timeout / 2) == []
    (event,) = sub.poll(1.0 + timeout)
    assert (event.kind, event.reason, event.stream) == ("stale", "stream-lost", "MU01")
    assert sub.next_deadline() == float("inf")
    assert sub.poll(5.0) == []
    # after a loss the old smpCnt is no reference: no bogus gap on recovery
    assert kinds(sub.receive(frame(3000), 5.0)) == [
        ("recovered", "sample-after-loss"), ("accepted", "sample")]
    assert sub.counts == {"accepted:sample": 2, "stale:stream-lost": 1,
                          "recovered:sample-after-loss": 1}


def test_loss_timeout_counts_frame_periods() -> None:
    sub = SvSubscriber([replace(CONFIG, no_asdu=4)], loss_periods=3)
    sub.receive(frame(0, 1, 2, 3), 0.0)
    assert sub.next_deadline() == pytest.approx(3 * 4 * PERIOD)


@pytest.mark.parametrize(("raw", "reason"), [
    (frame(0, dst=bytes.fromhex("010ccd040002")), "not-subscribed"),
    (frame(0, appid=0x4002), "not-subscribed"),
    (frame(0, sv_id="MU02"), "not-subscribed"),
    (frame(0, conf_rev=2), "conf-rev-mismatch"),
    (frame(0, sbit=True), "simulation"),
    (frame(0)[:12] + b"\x88\xb8" + frame(0)[14:], "not-sv"),
    (frame(0)[:30], "truncated"),
    (frame(0)[:-1], "truncated"),
    (b"\x01", "truncated"),
])
def test_rejections(sub: SvSubscriber, raw: bytes, reason: str) -> None:
    assert kinds(sub.receive(raw, 0.0)) == [("rejected", reason)]
    assert sub.next_deadline() == float("inf")


def test_simulation_mode_accepts_simulated_samples() -> None:
    sub = SvSubscriber([CONFIG], simulation_mode=True)
    assert kinds(sub.receive(frame(0, sbit=True), 0.0)) == [("accepted", "sample")]


def test_receive_l2_for_cooked_captures() -> None:
    sub = SvSubscriber([replace(CONFIG, dst_mac=b"")])
    raw = frame(0)
    events: list[WireEvent] = []
    sub.receive_l2(None, raw[6:12], raw[12:], 0.0, events)
    assert kinds(events) == [("accepted", "sample")]


def test_min_loss_timeout_is_a_floor() -> None:
    sub = SvSubscriber([CONFIG], min_loss_timeout=0.5)
    sub.receive(frame(0), 1.0)
    assert sub.next_deadline() == pytest.approx(1.5)
    assert sub.poll(1.49) == []
    assert kinds(sub.poll(1.5)) == [("stale", "stream-lost")]


SECURE = replace(CONFIG, security_required=True)
KEY = Key(3, b"\x33" * 16)
KEYS = KeyStore({CONFIG.sv_id: KeyRing(HMAC_SHA256_128, {3: KEY})})
UTC = 1_765_500_000.0  # what keys are judged by; `now` is the supervision's clock


@pytest.mark.parametrize(("raw", "reason"), [
    (frame(0), "auth-missing"),
    (sign(frame(0), KEY, HMAC_SHA256_128)[:-1], "auth-truncated"),
    (sign(frame(0), Key(3, b"\x00" * 16), HMAC_SHA256_128), "auth-bad-mac"),
    (sign(frame(0), Key(8, b"\x33" * 16), HMAC_SHA256_128), "auth-unknown-key"),
], ids=lambda value: value if isinstance(value, str) else None)
def test_a_secure_stream_rejects_each_bad_tag_with_its_reason(raw: bytes, reason: str) -> None:
    sub = SvSubscriber([SECURE], keys=KEYS)
    assert kinds(sub.receive(raw, 0.0, UTC)) == [("rejected", reason)]
    assert sub.counts == {f"rejected:{reason}": 1}


def test_a_secure_stream_accepts_signed_samples_and_rejects_a_replay() -> None:
    sub = SvSubscriber([SECURE], keys=KEYS)
    first, second = (sign(frame(n), KEY, HMAC_SHA256_128) for n in (0, 1))
    assert kinds(sub.receive(first, 0.0, UTC)) == [("accepted", "sample")]
    assert kinds(sub.receive(second, PERIOD, UTC + PERIOD)) == [("accepted", "sample")]
    assert kinds(sub.receive(second, 2 * PERIOD, UTC + 2 * PERIOD)) == [
        ("rejected", "duplicate")]


def test_a_secure_streams_key_expires_on_utc() -> None:
    ending = Key(3, KEY.secret, valid_until=UTC)
    sub = SvSubscriber([SECURE], keys=KeyStore({CONFIG.sv_id: KeyRing(HMAC_SHA256_128,
                                                                       {3: ending})}))
    first, second = (sign(frame(n), ending, HMAC_SHA256_128) for n in (0, 1))
    assert kinds(sub.receive(first, 0.0, UTC - PERIOD)) == [("accepted", "sample")]
    assert kinds(sub.receive(second, PERIOD, UTC)) == [("rejected", "auth-key-expired")]
    with pytest.raises(ValueError, match="utc"):
        sub.receive(second, 2 * PERIOD)
