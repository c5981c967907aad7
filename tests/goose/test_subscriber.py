"""The GOOSE subscriber: demultiplexing on dst MAC + APPID + gocbRef, configuration checks,
stNum/sqNum supervision (duplicate, out of order, replay, restart, missed change, wrap),
TAL expiry from a timer, simulation, and an event with a counted reason for every frame."""

from __future__ import annotations

from dataclasses import replace

import pytest

from ied._accel import WHY_PYTHON, fast
from ied.data import Data, UtcTime
from ied.goose.pdu import GoosePdu, encode_frame
from ied.goose.publisher import COUNTER_MAX, GoosePublisher
from ied.goose.stream import GooseStreamConfig
from ied.goose.subscriber import GooseSubscriber
from ied.security.extension import sign
from ied.security.keys import Key, KeyRing, KeyStore
from ied.security.mac import HMAC_SHA256_128
from ied.supervision import WireEvent

DST = bytes.fromhex("010ccd010001")
SRC = bytes.fromhex("020000000001")
CONFIG = GooseStreamConfig(DST, 0x1001, "R21PROT/LLN0$GO$gcb", "R21PROT/LLN0$ds", conf_rev=2,
                           num_entries=1)
T0 = 1_765_500_000.0
PDU = GoosePdu(
    gocb_ref=CONFIG.gocb_ref, time_allowed_to_live=1000, dat_set=CONFIG.dat_set,
    t=UtcTime.from_timestamp(T0), st_num=1, sq_num=0, conf_rev=2,
    all_data=(Data("boolean", True),),
)


def frame(st: int = 1, sq: int = 0, t: float = T0, dst: bytes = DST, appid: int = 0x1001,
          sbit: bool = False, **changes: object) -> bytes:
    pdu = replace(PDU, st_num=st, sq_num=sq, t=UtcTime.from_timestamp(t), **changes)
    return encode_frame(pdu, dst, SRC, appid, simulation_bit=sbit)


def kinds(events: list[WireEvent]) -> list[tuple[str, str]]:
    return [(e.kind, e.reason) for e in events]


@pytest.fixture
def sub() -> GooseSubscriber:
    return GooseSubscriber([CONFIG])


def test_first_frame_is_accepted_with_the_decoded_message(sub: GooseSubscriber) -> None:
    (event,) = sub.receive(frame(), now=1.0)
    assert (event.kind, event.reason, event.stream, event.time) == (
        "accepted", "first", CONFIG.gocb_ref, 1.0)
    assert event.message.pdu.all_data == PDU.all_data  # type: ignore[attr-defined]
    assert sub.counts == {"accepted:first": 1}


@pytest.mark.parametrize("wrong", [
    {"dst": bytes.fromhex("010ccd010002")},
    {"appid": 0x1002},
    {"gocb_ref": "R21PROT/LLN0$GO$other"},
])
def test_all_of_dst_appid_and_gocb_ref_must_match(sub: GooseSubscriber,
                                                  wrong: dict[str, object]) -> None:
    assert kinds(sub.receive(frame(**wrong), 1.0)) == [("rejected", "not-subscribed")]


def test_streams_sharing_an_address_are_supervised_apart() -> None:
    other = replace(CONFIG, gocb_ref="R21PROT/LLN0$GO$gcb2")
    sub = GooseSubscriber([CONFIG, other])
    assert kinds(sub.receive(frame(st=5), 1.0)) == [("accepted", "first")]
    assert kinds(sub.receive(frame(st=1, gocb_ref=other.gocb_ref), 1.0)) == [
        ("accepted", "first")]
    assert kinds(sub.receive(frame(st=6), 1.1)) == [("accepted", "new-state")]
    assert {s.gocb_ref for s in sub.streams()} == {CONFIG.gocb_ref, other.gocb_ref}


@pytest.mark.parametrize(("second", "expected"), [
    (dict(st=1, sq=5), [("accepted", "retransmission")]),
    (dict(st=1, sq=9), [("accepted", "retransmission")]),          # lost retransmissions
    (dict(st=1, sq=4), [("rejected", "duplicate")]),
    (dict(st=1, sq=3), [("rejected", "out-of-order")]),
    (dict(st=2, sq=0, t=T0 + 1), [("accepted", "new-state")]),
    (dict(st=5, sq=0, t=T0 + 1), [("missed-change", "stnum-gap"), ("accepted", "new-state")]),
    (dict(st=1, sq=0, t=T0 + 60), [("restart", "sqnum-reset"), ("accepted", "new-state")]),
    (dict(st=1, sq=5, t=T0 - 60), [("rejected", "replay")]),       # same state, older t
    (dict(st=2, sq=0, t=T0 - 1), [("rejected", "stnum-ahead-older-t")]),  # replayed capture
    (dict(st=5, sq=0, t=T0 - 1), [("rejected", "stnum-ahead-older-t")]),  # not a missed change
    (dict(st=2, sq=0, t=T0), [("accepted", "new-state")]),          # t not older: accepted
])
def test_sequence_after_st1_sq4(sub: GooseSubscriber, second: dict[str, float],
                                expected: list[tuple[str, str]]) -> None:
    sub.receive(frame(st=1, sq=4), 1.0)
    assert kinds(sub.receive(frame(**second), 1.1)) == expected  # type: ignore[arg-type]


@pytest.mark.parametrize(("second", "expected"), [
    (dict(st=3, sq=0, t=T0 + 60), [("restart", "stnum-reset"), ("accepted", "new-state")]),
    (dict(st=3, sq=0, t=T0 - 60), [("rejected", "replay")]),
    (dict(st=3, sq=0, t=T0), [("rejected", "replay")]),             # t not newer
])
def test_lower_st_num_is_a_restart_only_with_a_newer_t(sub: GooseSubscriber,
                                                       second: dict[str, float],
                                                       expected: list[tuple[str, str]]) -> None:
    sub.receive(frame(st=10), 1.0)
    assert kinds(sub.receive(frame(**second), 1.1)) == expected  # type: ignore[arg-type]


def test_a_rejected_frame_does_not_move_the_reference(sub: GooseSubscriber) -> None:
    sub.receive(frame(st=10), 1.0)
    sub.receive(frame(st=3, t=T0 - 60), 1.1)             # replay: rejected
    assert kinds(sub.receive(frame(st=10, sq=1), 1.2)) == [("accepted", "retransmission")]
    assert kinds(sub.receive(frame(st=4, t=T0 - 50), 1.3)) == [("rejected", "replay")]


def test_a_replay_ahead_with_an_older_t_does_not_move_the_reference(sub: GooseSubscriber) -> None:
    """A capture from before the publisher restarted has stNums ahead of its new sequence;
    its older t gives it away, and the stream keeps the restarted state."""
    sub.receive(frame(st=10, t=T0 + 10), 1.0)
    sub.receive(frame(st=1, t=T0 + 20), 1.1)              # restart: stNum 1, newer t
    assert kinds(sub.receive(frame(st=11, t=T0 + 11), 1.2)) == [
        ("rejected", "stnum-ahead-older-t")]
    assert kinds(sub.receive(frame(st=1, sq=1, t=T0 + 20), 1.3)) == [
        ("accepted", "retransmission")]
    assert sub.counts["rejected:stnum-ahead-older-t"] == 1


@pytest.mark.parametrize(("first", "second", "expected"), [
    (dict(st=COUNTER_MAX), dict(st=1, t=T0 + 1), [("accepted", "new-state")]),
    (dict(st=COUNTER_MAX - 1), dict(st=2, t=T0 + 1),
     [("missed-change", "stnum-gap"), ("accepted", "new-state")]),
    (dict(st=7, sq=COUNTER_MAX), dict(st=7, sq=1), [("accepted", "retransmission")]),
    (dict(st=7, sq=1), dict(st=7, sq=COUNTER_MAX), [("rejected", "out-of-order")]),  # behind
])
def test_counters_wrap(sub: GooseSubscriber, first: dict[str, int], second: dict[str, float],
                       expected: list[tuple[str, str]]) -> None:
    sub.receive(frame(**first), 1.0)  # type: ignore[arg-type]
    assert kinds(sub.receive(frame(**second), 1.1)) == expected  # type: ignore[arg-type]


def test_tal_expiry_is_raised_by_the_timer(sub: GooseSubscriber) -> None:
    assert sub.next_deadline() == float("inf")
    assert sub.is_stale(CONFIG.gocb_ref)                 # nothing received yet
    sub.receive(frame(time_allowed_to_live=40), now=5.0)
    assert not sub.is_stale(CONFIG.gocb_ref)
    assert sub.next_deadline() == pytest.approx(5.04)
    assert sub.poll(5.039) == []
    (event,) = sub.poll(5.04)
    assert (event.kind, event.reason, event.stream) == ("stale", "tal-expired", CONFIG.gocb_ref)
    assert sub.is_stale(CONFIG.gocb_ref)
    assert sub.next_deadline() == float("inf")
    assert sub.poll(9.0) == []                           # reported once
    assert kinds(sub.receive(frame(sq=1), 9.5)) == [
        ("recovered", "frame-after-stale"), ("accepted", "retransmission")]
    assert sub.next_deadline() == pytest.approx(10.5)   # TAL 1000 ms of the new frame


@pytest.mark.parametrize(("changes", "reason"), [(1, "sqnum-reset"), (3, "stnum-reset")])
def test_a_restarted_publisher_is_seen_stale_then_restarted(changes: int, reason: str) -> None:
    """A relay killed and started again (`ied fleet --kill`): its subscriber finds the stream
    stale at its TAL, then the new process's publisher starts again at stNum 1 sqNum 0 with
    a newer t, which is a restart, not a replay, on the C path and the reference alike."""
    sub = GooseSubscriber([CONFIG])
    before = GoosePublisher(CONFIG, SRC, min_tal=0.05)
    frames = [before.change(PDU.all_data, 0.0 + n, T0 + n) for n in range(changes)]
    frames += before.poll(changes + 0.01)                       # one retransmission
    for n, raw in enumerate(frames):
        sub.receive(raw, changes - 1 + n * 0.001)
    last = sub.next_deadline()
    assert [e.kind for e in sub.poll(last)] == ["stale"]
    after = GoosePublisher(CONFIG, SRC, min_tal=0.05)           # the new process
    first = after.change(PDU.all_data, last + 1, T0 + 60)
    assert (after.pdu.st_num, after.pdu.sq_num) == (1, 0)     # type: ignore[union-attr]
    assert kinds(sub.receive(first, last + 1)) == [
        ("restart", reason), ("recovered", "frame-after-stale"), ("accepted", "new-state")]
    assert not sub.is_stale(CONFIG.gocb_ref)


def test_each_frame_extends_the_deadline_by_its_own_tal(sub: GooseSubscriber) -> None:
    sub.receive(frame(time_allowed_to_live=40), 1.0)
    sub.receive(frame(sq=1, time_allowed_to_live=2000), 1.02)
    assert sub.next_deadline() == pytest.approx(3.02)
    assert sub.poll(1.05) == []


@pytest.mark.parametrize(("changes", "reason"), [
    ({"dat_set": "R21PROT/LLN0$other"}, "dat-set-mismatch"),
    ({"conf_rev": 3}, "conf-rev-mismatch"),
    ({"all_data": (Data("boolean", True), Data("boolean", False))}, "entries-config-mismatch"),
])
def test_configuration_mismatches(sub: GooseSubscriber, changes: dict[str, object],
                                  reason: str) -> None:
    (event,) = sub.receive(frame(**changes), 1.0)
    assert (event.kind, event.reason, event.stream) == ("rejected", reason, CONFIG.gocb_ref)
    assert sub.is_stale(CONFIG.gocb_ref)


def test_entry_count_is_not_checked_when_not_configured() -> None:
    sub = GooseSubscriber([replace(CONFIG, num_entries=None)])
    extra = (Data("boolean", True), Data("integer", 1))
    assert kinds(sub.receive(frame(all_data=extra), 1.0)) == [("accepted", "first")]


@pytest.mark.parametrize("sim", [{"sbit": True}, {"simulation": True}])
def test_simulation_frames_need_simulation_mode(sim: dict[str, bool]) -> None:
    assert kinds(GooseSubscriber([CONFIG]).receive(frame(**sim), 1.0)) == [
        ("rejected", "simulation")]
    assert kinds(GooseSubscriber([CONFIG], simulation_mode=True).receive(frame(**sim), 1.0)) == [
        ("accepted", "first")]


@pytest.mark.parametrize(("raw", "reason"), [
    (b"\x01\x0c", "truncated"),
    (frame()[:40], "truncated"),
    (frame()[:12] + b"\x08\x00" + frame()[14:], "not-goose"),
    (frame()[:-1], "truncated"),
])
def test_undecodable_frames_are_rejected_with_the_decoder_reason(sub: GooseSubscriber,
                                                                 raw: bytes, reason: str) -> None:
    (event,) = sub.receive(raw, 1.0)
    assert (event.kind, event.reason) == ("rejected", reason)
    assert sub.counts == {f"rejected:{reason}": 1}


def test_bad_pdu_of_a_subscribed_address_names_the_reason(sub: GooseSubscriber) -> None:
    good = frame()
    bad = good[:-3] + b"\x83\x02\xff"  # boolean of 2 octets (runs past allData)
    (event,) = sub.receive(bad, 1.0)
    assert (event.kind, event.reason) == ("rejected", "length-overrun")
    assert "length-overrun" in event.detail


def test_counts_every_outcome(sub: GooseSubscriber) -> None:
    for raw in (frame(), frame(), frame(sq=1), frame(appid=7), frame(st=3, t=T0 + 1)):
        sub.receive(raw, 1.0)
    assert sub.counts == {"accepted:first": 1, "rejected:duplicate": 1,
                          "accepted:retransmission": 1, "rejected:not-subscribed": 1,
                          "missed-change:stnum-gap": 1, "accepted:new-state": 1}


def test_receive_l2_without_destination_matches_an_empty_address() -> None:
    sub = GooseSubscriber([replace(CONFIG, dst_mac=b"")])
    raw = frame()
    events: list[WireEvent] = []
    sub.receive_l2(None, raw[6:12], raw[12:], 1.0, events)
    assert kinds(events) == [("accepted", "first")]


def test_publisher_to_subscriber_and_stale_when_it_stops() -> None:
    config = replace(CONFIG, min_time=0.004, max_time=0.064, num_entries=1)
    pub = GoosePublisher(config, SRC)
    sub = GooseSubscriber([config])
    events = sub.receive(pub.change((Data("boolean", False),), 0.0, T0), 0.0)
    now = 0.0
    while now < 0.5:
        now = pub.next_deadline()
        for raw in pub.poll(now):
            events += sub.receive(raw, now)
        events += sub.poll(now)
    events += sub.receive(pub.change((Data("boolean", True),), 0.5, T0 + 0.5), 0.5)
    assert {e.kind for e in events} == {"accepted"}
    assert [e.reason for e in events][:2] == ["first", "retransmission"]
    assert events[-1].reason == "new-state"
    # the publisher goes silent: stale one TAL after its last frame, not before
    last_tal = 2 * 0.004
    assert sub.next_deadline() == pytest.approx(0.5 + last_tal)
    assert sub.poll(0.5 + last_tal - 1e-6) == []
    assert kinds(sub.poll(sub.next_deadline())) == [("stale", "tal-expired")]


class _Counting(GooseSubscriber):
    """A subscriber that counts the frames it decodes."""

    decoded = 0

    def supervise(self, message: object, now: float, events: list[WireEvent]) -> None:
        self.decoded += 1
        super().supervise(message, now, events)  # type: ignore[arg-type]


def test_a_copy_of_the_last_accepted_frame_is_a_duplicate_without_decoding_it() -> None:
    """What a flood of one captured frame costs: a lookup, with the reference's outcome."""
    sub = _Counting([CONFIG])
    first, second = frame(1, 0), frame(1, 1)
    assert kinds(sub.receive(first, 1.0)) == [("accepted", "first")]
    (event,) = sub.receive(first, 1.1)
    assert (event.kind, event.reason, event.stream, event.detail) == (
        "rejected", "duplicate", CONFIG.gocb_ref, "stNum 1 sqNum 0")
    assert sub.decoded == 1
    # After the next accepted frame the old one is no copy: the reference names it.
    assert kinds(sub.receive(second, 1.2)) == [("accepted", "retransmission")]
    assert kinds(sub.receive(first, 1.3)) == [("rejected", "out-of-order")]
    assert kinds(sub.receive(second, 1.4)) == [("rejected", "duplicate")]
    assert sub.decoded == 3
    assert sub.counts == {"accepted:first": 1, "accepted:retransmission": 1,
                          "rejected:duplicate": 2, "rejected:out-of-order": 1}


@pytest.mark.skipif(fast is None, reason=f"only C decodes a bytearray: {WHY_PYTHON}")
def test_a_frame_accepted_from_a_bytearray_ends_the_copy_before_it() -> None:
    """The frame kept as the last accepted is forgotten though the next one accepted is not
    kept (not bytes): the older frame again gets the reference's outcome (a subscriber
    fed only bytearrays, which never takes the copy lookup), not a stale duplicate."""
    sub, reference = GooseSubscriber([CONFIG]), GooseSubscriber([CONFIG])
    first, second = frame(1, 0), frame(1, 1)
    outcomes = []
    for now, raw in [(1.0, first), (1.1, bytearray(second)), (1.2, first)]:
        got, want = sub.receive(raw, now), reference.receive(bytearray(raw), now)
        assert [(e.kind, e.reason, e.detail) for e in got] == [
            (e.kind, e.reason, e.detail) for e in want]
        outcomes += kinds(got)
    assert outcomes == [("accepted", "first"), ("accepted", "retransmission"),
                        ("rejected", "out-of-order")]


def test_a_stream_configured_again_forgets_its_last_frame() -> None:
    sub = GooseSubscriber([CONFIG])
    sub.receive(frame(), 1.0)
    sub.add_stream(CONFIG)
    assert kinds(sub.receive(frame(), 1.1)) == [("accepted", "first")]


# IEC 62351-6: a stream that requires security, under one key ring.
SECURE = replace(CONFIG, security_required=True)
KEY = Key(5, b"\x5a" * 16)
OLD_KEY = Key(4, b"\x4b" * 16, valid_until=T0)
KEYS = KeyStore({CONFIG.gocb_ref: KeyRing(HMAC_SHA256_128, {5: KEY, 4: OLD_KEY})})


def signed(raw: bytes, key: Key = KEY) -> bytes:
    return sign(raw, key, HMAC_SHA256_128)


def _flip(raw: bytes, at: int) -> bytes:
    return raw[:at] + bytes((raw[at] ^ 1,)) + raw[at + 1:]


@pytest.mark.parametrize(("raw", "reason"), [
    (frame(), "auth-missing"),
    (signed(frame())[:-2], "auth-truncated"),
    (signed(frame(), Key(5, b"\x00" * 16)), "auth-bad-mac"),         # forged
    (_flip(signed(frame()), 60), "auth-bad-mac"),                    # tampered
    (signed(frame(), Key(9, b"\x5a" * 16)), "auth-unknown-key"),
    (signed(frame(), OLD_KEY), "auth-key-expired"),                 # rotated out at T0
], ids=lambda value: value if isinstance(value, str) else None)
def test_a_secure_stream_rejects_each_bad_tag_with_its_reason(raw: bytes, reason: str) -> None:
    sub = GooseSubscriber([SECURE], keys=KEYS)
    events = sub.receive(raw, 1.0, T0)
    assert kinds(events) == [("rejected", reason)]
    assert events[0].stream == CONFIG.gocb_ref
    assert sub.counts == {f"rejected:{reason}": 1}
    assert sub.unheard() == [CONFIG.gocb_ref]


def test_a_secure_stream_accepts_signed_frames_and_rejects_their_replay() -> None:
    sub = GooseSubscriber([SECURE], keys=KEYS)
    first, second = signed(frame(1, 0)), signed(frame(1, 1))
    assert kinds(sub.receive(first, 1.0, T0)) == [("accepted", "first")]
    assert kinds(sub.receive(second, 2.0, T0 + 1)) == [("accepted", "retransmission")]
    assert kinds(sub.receive(first, 3.0, T0 + 2)) == [("rejected", "out-of-order")]
    assert kinds(sub.receive(second, 3.0, T0 + 2)) == [("rejected", "duplicate")]


def test_a_secure_streams_copy_is_checked_again_as_its_key_may_have_expired() -> None:
    sub = GooseSubscriber([SECURE], keys=KEYS)
    old = signed(frame(), OLD_KEY)
    assert kinds(sub.receive(old, 1.0, T0 - 1)) == [("accepted", "first")]
    assert kinds(sub.receive(old, 3.0, T0 + 1)) == [("rejected", "auth-key-expired")]


def test_a_previous_key_is_accepted_while_valid() -> None:
    sub = GooseSubscriber([SECURE], keys=KEYS)
    assert kinds(sub.receive(signed(frame(), OLD_KEY), 1.0, T0 - 1)) == [("accepted", "first")]


def test_a_keys_validity_is_judged_on_utc_not_on_the_supervision_clock() -> None:
    """The same frame at the same `now`: accepted before the key's UTC end, expired after."""
    old = signed(frame(), OLD_KEY)
    before, after = (GooseSubscriber([SECURE], keys=KEYS) for _ in range(2))
    assert kinds(before.receive(old, T0 + 5, T0 - 1)) == [("accepted", "first")]
    assert kinds(after.receive(old, T0 - 5, T0)) == [("rejected", "auth-key-expired")]


def test_a_secure_stream_received_without_utc_fails_loudly() -> None:
    sub = GooseSubscriber([SECURE], keys=KEYS)
    with pytest.raises(ValueError, match="utc"):
        sub.receive(signed(frame()), 1.0)
    assert kinds(GooseSubscriber([CONFIG]).receive(frame(), 1.0)) == [("accepted", "first")]


def test_without_security_required_signed_and_plain_frames_are_accepted() -> None:
    sub = GooseSubscriber([CONFIG])
    assert kinds(sub.receive(signed(frame(1, 0)), T0)) == [("accepted", "first")]
    assert kinds(sub.receive(frame(1, 1), T0)) == [("accepted", "retransmission")]
