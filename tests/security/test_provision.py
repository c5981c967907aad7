"""Key files for a whole SCD: a key per stream, or a rotation of them; derived keys the same
from the same seed and unrelated across streams, ids and seeds, random keys never the same
twice."""

from __future__ import annotations

import secrets

import pytest

from ied.security.keys import MIN_KEY_OCTETS, dump_keystore, parse_keystore
from ied.security.mac import HMAC_SHA256, HMAC_SHA256_128
from ied.security.provision import FIRST_KEY_ID, provision_keystore, rotation

STREAMS = ["R12PROT/LLN0$GO$gcbStatus", "R21PROT/LLN0$GO$gcbStatus", "MU1MU/smvMeas"]


def secrets_of(store: object) -> list[bytes]:
    return [ring.key(FIRST_KEY_ID).secret for ring in store.rings.values()]  # type: ignore[attr-defined]


def test_every_stream_gets_one_key_valid_always_under_the_algorithm() -> None:
    store = provision_keystore(STREAMS, HMAC_SHA256, random_bytes=secrets.token_bytes)
    assert list(store.rings) == STREAMS
    for ring in store.rings.values():
        assert ring.algorithm == HMAC_SHA256
        assert list(ring.keys) == [FIRST_KEY_ID]
        assert ring.current(-1e12) == ring.current(1e12) == ring.key(FIRST_KEY_ID)
    assert all(len(s) >= MIN_KEY_OCTETS for s in secrets_of(store))


def test_a_seed_gives_the_same_file_twice_and_distinct_keys_per_stream() -> None:
    one = provision_keystore(STREAMS, HMAC_SHA256_128, seed="lab")
    again = provision_keystore(STREAMS, HMAC_SHA256_128, seed="lab")
    assert dump_keystore(one) == dump_keystore(again)
    assert len(set(secrets_of(one))) == len(STREAMS)
    other = provision_keystore(STREAMS, HMAC_SHA256_128, seed="lab2")
    assert not set(secrets_of(one)) & set(secrets_of(other))


def test_random_keys_differ_between_runs_and_read_back() -> None:
    one = provision_keystore(STREAMS, HMAC_SHA256_128, random_bytes=secrets.token_bytes)
    two = provision_keystore(STREAMS, HMAC_SHA256_128, random_bytes=secrets.token_bytes)
    assert not set(secrets_of(one)) & set(secrets_of(two))
    assert parse_keystore(dump_keystore(one)) == one


def test_random_keys_come_from_the_callers_source_and_need_one() -> None:
    drawn: list[int] = []

    def counter(octets: int) -> bytes:
        drawn.append(octets)
        return len(drawn).to_bytes(octets, "big")

    store = provision_keystore(STREAMS, HMAC_SHA256_128, random_bytes=counter)
    assert secrets_of(store) == [n.to_bytes(32, "big") for n in (1, 2, 3)]
    assert drawn == [32] * len(STREAMS)
    seeded = provision_keystore(STREAMS, HMAC_SHA256_128, seed="lab", random_bytes=counter)
    assert len(drawn) == len(STREAMS)  # a seed draws nothing
    assert seeded == provision_keystore(STREAMS, HMAC_SHA256_128, seed="lab")
    with pytest.raises(ValueError, match="random source"):
        provision_keystore(STREAMS, HMAC_SHA256_128)


def test_a_rotation_schedule_gives_successive_overlapping_keys_that_read_back() -> None:
    schedule = rotation(1_800_000_000.0, 3600.0, 3, 60.0)
    assert schedule == [(1_800_000_000.0, 1_800_003_660.0), (1_800_003_600.0, 1_800_007_260.0),
                        (1_800_007_200.0, 1_800_010_800.0)]
    store = provision_keystore(STREAMS, HMAC_SHA256_128, seed="lab", schedule=schedule)
    ring = store.ring(STREAMS[0])
    assert [(k.key_id, k.valid_from, k.valid_until) for k in ring.keys.values()] == [
        (FIRST_KEY_ID + i, *times) for i, times in enumerate(schedule)]
    assert len({k.secret for r in store.rings.values() for k in r.keys.values()}) == 9
    plain = provision_keystore(STREAMS, HMAC_SHA256_128, seed="lab").ring(STREAMS[0])
    assert ring.key(FIRST_KEY_ID).secret == plain.key(FIRST_KEY_ID).secret  # type: ignore[union-attr]
    assert parse_keystore(dump_keystore(store)) == store


@pytest.mark.parametrize(("every", "count", "overlap"), [(0.0, 2, 0.0), (60.0, 0, 0.0),
                                                         (60.0, 2, 60.0), (60.0, 2, -1.0)])
def test_a_rotation_that_cannot_be_is_refused(every: float, count: int, overlap: float) -> None:
    with pytest.raises(ValueError):
        rotation(0.0, every, count, overlap)
