"""Key files: what parses, and the UsageError naming what does not."""

from __future__ import annotations

from pathlib import Path

import pytest

from ied.errors import UsageError
from ied.security.keys import Key, dump_keystore, load_keystore, parse_keystore
from ied.security.mac import HMAC_SHA256, HMAC_SHA256_128

GOOD = """
"R12PROT/LLN0$GO$gcbStatus":
  algorithm: hmac-sha256
  keys:
    - {id: 1, key: "000102030405060708090a0b0c0d0e0f", valid_until: 200}
    - {id: 2, key: "ffffffffffffffffffffffffffffffff", valid_from: 100}
MU1SV:
  keys:
    - {id: 7, key: "00112233445566778899aabbccddeeff00112233"}
"""


def test_a_key_file_gives_each_stream_its_ring() -> None:
    store = parse_keystore(GOOD)
    ring = store.ring("R12PROT/LLN0$GO$gcbStatus")
    assert ring.algorithm == HMAC_SHA256
    assert ring.key(1) == Key(1, bytes(range(16)), valid_until=200.0)
    assert ring.current(150.0) == ring.key(2)
    assert store.ring("MU1SV").algorithm == HMAC_SHA256_128  # the default
    assert store.ring("unlisted").key(1) is None


def test_load_reads_the_file(tmp_path: Path) -> None:
    path = tmp_path / "keys.yaml"
    path.write_text(GOOD)
    assert load_keystore(path) == parse_keystore(GOOD)
    with pytest.raises(UsageError, match=r"missing\.yaml"):
        load_keystore(tmp_path / "missing.yaml")


@pytest.mark.parametrize(("text", "message"), [
    ("[1, 2]", "expected a mapping"),
    ("a: {keys: 3}", "list of keys"),
    ("a: {keys: [{id: 1}]}", "needs an id and a key"),
    ("a: {keys: [{id: 1, key: zz}]}", "not hexadecimal"),
    ("a: {keys: [{id: 1, key: '0011'}]}", "2 octets"),
    ("a: {keys: [{id: -1, key: '" + "00" * 16 + "'}]}", "key id -1"),
    ("a: {keys: [{id: 1, key: '" + "00" * 16 + "', colour: red}]}", "colour"),
    ("a: {keys: [{id: 1, key: '" + "00" * 16 + "', valid_from: 5, valid_until: 5}]}",
     "never"),
    ("a: {keys: [{id: 1, key: '" + "00" * 16 + "'}, {id: 1, key: '" + "11" * 16 + "'}]}",
     "given twice"),
    ("a: {algorithm: md5, keys: []}", "unknown MAC algorithm"),
    ("a: [", "not YAML"),
])
def test_bad_key_files_are_usage_errors(text: str, message: str) -> None:
    with pytest.raises(UsageError, match=message):
        parse_keystore(text)


def test_a_dumped_key_file_reads_back_as_the_same_store() -> None:
    store = parse_keystore(GOOD)
    assert parse_keystore(dump_keystore(store)) == store
