"""Which streams a daemon authenticates. A key file handed to a daemon (`--keys`) makes
every stream it lists authenticated, as SCL securityEnable does for the blocks it marks:
the publisher signs the stream and every subscriber requires a valid tag on it. A stream
that neither the file lists nor the SCL marks stays plain, so one file can secure a whole
fleet without regenerating its SCD."""

from __future__ import annotations

from dataclasses import replace
from typing import TypeVar

from ied.errors import UsageError
from ied.goose.stream import GooseStreamConfig
from ied.security.keys import KeyRing, KeyStore
from ied.sv.stream import SvStreamConfig

StreamConfig = TypeVar("StreamConfig", GooseStreamConfig, SvStreamConfig)


def stream_name(config: GooseStreamConfig | SvStreamConfig) -> str:
    """The name a key file lists a stream by: its gocbRef, or its svID."""
    return config.gocb_ref if isinstance(config, GooseStreamConfig) else config.sv_id


def requiring(config: StreamConfig, keys: KeyStore | None) -> StreamConfig:
    """`config` as a subscriber takes it: requiring a tag when the key file lists it."""
    if config.security_required or keys is None or not keys.lists(stream_name(config)):
        return config
    return replace(config, security_required=True)


def signing_ring(config: GooseStreamConfig | SvStreamConfig,
                 keys: KeyStore | None) -> KeyRing | None:
    """The ring a publisher of `config` signs with: its stream's in the key file; None
    (plain frames) when the file does not list it. UsageError when the SCL requires a tag
    and no key is given: every subscriber would refuse an unsigned frame."""
    name = stream_name(config)
    if keys is not None and keys.lists(name):
        return keys.ring(name)
    if config.security_required:
        missing = "give --keys FILE" if keys is None else "the key file has no key for it"
        raise UsageError(f"{name} requires a tag (SCL securityEnable): {missing}")
    return None
