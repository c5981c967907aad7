"""`ied keys generate`: a key file for every control block of the SCD, which the daemons'
`--keys` reads; with a seed the same file each time, without one fresh keys."""

from __future__ import annotations

import stat
from pathlib import Path

import pytest

import ied.cli
from ied.errors import EXIT_BAD_INPUT
from ied.scl.loader import load
from ied.scl.naming import DataSetNames
from ied.security.keys import load_keystore
from ied.security.mac import HMAC_SHA256, HMAC_SHA256_128

REPO = Path(__file__).resolve().parents[2]
SCD = REPO / "scl" / "microgrid.scd"


def generate(out: Path, *options: str) -> int:
    return ied.cli.main(["keys", "generate", "--scl", str(SCD), "-o", str(out), *options])


def test_every_control_block_of_the_scd_gets_a_key_the_daemons_can_read(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "keys.yaml"
    assert generate(out) == 0
    names = DataSetNames.from_document(load(SCD))
    store = load_keystore(out)
    assert set(store.rings) == {*names.goose, *names.sv}
    assert {ring.algorithm for ring in store.rings.values()} == {HMAC_SHA256_128}
    assert stat.S_IMODE(out.stat().st_mode) == 0o600  # keys: the owner's only
    assert f"{len(names.goose)} GOOSE and {len(names.sv)} SV" in capsys.readouterr().err


def test_an_existing_readable_key_file_becomes_the_owners_only(tmp_path: Path) -> None:
    out = tmp_path / "keys.yaml"
    out.write_text("old\n")
    out.chmod(0o644)
    assert generate(out, "--seed", "lab") == 0
    assert stat.S_IMODE(out.stat().st_mode) == 0o600
    assert load_keystore(out).ring("MU1MU/smvMeas")


def test_a_seed_gives_the_same_file_and_no_seed_fresh_keys(tmp_path: Path) -> None:
    files = [tmp_path / f"{n}.yaml" for n in range(4)]
    for path, options in zip(files, (["--seed", "lab"], ["--seed", "lab"], [], []),
                             strict=True):
        assert generate(path, *options, "--algorithm", HMAC_SHA256.name) == 0
    assert files[0].read_bytes() == files[1].read_bytes()
    assert len({f.read_bytes() for f in files}) == 3
    assert load_keystore(files[2]).ring("MU1MU/smvMeas").algorithm == HMAC_SHA256


@pytest.mark.parametrize(("options", "words"), [
    (["--algorithm", "md5"], "unknown MAC algorithm"),
    (["--seed", ""], "--seed"),
])
def test_bad_options_are_exit_2(tmp_path: Path, options: list[str], words: str,
                                capsys: pytest.CaptureFixture[str]) -> None:
    assert generate(tmp_path / "k.yaml", *options) == EXIT_BAD_INPUT
    assert words in capsys.readouterr().err
    assert not (tmp_path / "k.yaml").exists()


def test_rotation_writes_successive_keys_in_utc_each_overlapping_the_next(
        tmp_path: Path) -> None:
    out = tmp_path / "keys.yaml"
    assert generate(out, "--seed", "lab", "--valid-from", "2027-01-01T00:00:00Z",
                    "--rotate-every", "30d", "--count", "3", "--overlap", "1h") == 0
    start, day = 1_798_761_600.0, 86400.0  # 2027-01-01T00:00:00Z in POSIX seconds
    ring = load_keystore(out).ring("MU1MU/smvMeas")
    assert [(k.key_id, k.valid_from, k.valid_until) for k in ring.keys.values()] == [
        (1, start, start + 30 * day + 3600), (2, start + 30 * day, start + 60 * day + 3600),
        (3, start + 60 * day, start + 90 * day)]
    assert len({k.secret for k in ring.keys.values()}) == 3
    assert ring.current(start + 30 * day + 1).key_id == 2  # type: ignore[union-attr]
    assert ring.current(start + 90 * day) is None           # no successor: none valid


def test_valid_for_limits_the_one_key(tmp_path: Path) -> None:
    out = tmp_path / "keys.yaml"
    assert generate(out, "--valid-from", "1767225600", "--valid-for", "12h") == 0
    ring = load_keystore(out).ring("MU1MU/smvMeas")
    assert [(k.key_id, k.valid_from, k.valid_until) for k in ring.keys.values()] == [
        (1, 1767225600.0, 1767225600.0 + 12 * 3600)]


@pytest.mark.parametrize(("options", "words"), [
    (["--count", "3"], "--rotate-every"),
    (["--valid-from", "1767225600"], "--valid-for"),
    (["--rotate-every", "1h", "--overlap", "2h"], "--overlap"),
    (["--valid-for", "soon"], "duration"),
    (["--valid-from", "2027-01-01T00:00:00", "--valid-for", "1h"], "UTC"),
])
def test_bad_validity_options_are_exit_2(tmp_path: Path, options: list[str], words: str,
                                         capsys: pytest.CaptureFixture[str]) -> None:
    assert generate(tmp_path / "k.yaml", *options) == EXIT_BAD_INPUT
    assert words in capsys.readouterr().err
    assert not (tmp_path / "k.yaml").exists()
