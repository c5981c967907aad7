"""What a key file does to a daemon's streams: listed ones are signed and require a tag,
unlisted ones stay plain, and an SCL that requires a tag without a key refuses to start."""

from __future__ import annotations

from dataclasses import replace

import pytest

from ied.errors import UsageError
from ied.goose.stream import GooseStreamConfig
from ied.security.mac import HMAC_SHA256_128
from ied.security.provision import provision_keystore
from ied.security.streams import requiring, signing_ring, stream_name
from ied.sv.stream import SvStreamConfig

GOOSE = GooseStreamConfig(bytes.fromhex("010ccd010001"), 1, "R12PROT/LLN0$GO$gcbStatus",
                          "R12PROT/LLN0$dsStatus")
SV = SvStreamConfig(bytes.fromhex("010ccd040001"), 0x4001, "MU1MU/smvMeas")
KEYS = provision_keystore([GOOSE.gocb_ref, SV.sv_id], HMAC_SHA256_128, seed="t")


def test_a_stream_is_named_by_its_gocbref_or_svid() -> None:
    assert (stream_name(GOOSE), stream_name(SV)) == (GOOSE.gocb_ref, SV.sv_id)


@pytest.mark.parametrize("config", [GOOSE, SV], ids=["goose", "sv"])
def test_a_listed_stream_requires_a_tag_and_is_signed_with_its_ring(
        config: GooseStreamConfig | SvStreamConfig) -> None:
    assert requiring(config, KEYS) == replace(config, security_required=True)
    assert signing_ring(config, KEYS) == KEYS.ring(stream_name(config))


@pytest.mark.parametrize("config", [GOOSE, SV], ids=["goose", "sv"])
def test_an_unlisted_stream_stays_plain(config: GooseStreamConfig | SvStreamConfig) -> None:
    other = provision_keystore(["someone else"], HMAC_SHA256_128, seed="t")
    for keys in (None, other):
        assert requiring(config, keys) is config
        assert signing_ring(config, keys) is None


def test_scl_securityenable_without_a_key_refuses_to_publish() -> None:
    secured = replace(GOOSE, security_required=True)
    assert requiring(secured, None) is secured
    with pytest.raises(UsageError, match="give --keys FILE"):
        signing_ring(secured, None)
    with pytest.raises(UsageError, match="no key for it"):
        signing_ring(secured, provision_keystore(["someone else"], HMAC_SHA256_128, seed="t"))
